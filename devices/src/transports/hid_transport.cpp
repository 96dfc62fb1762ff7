#include "signwright/devices/hid_transport.hpp"

#include <dlfcn.h>
#include <hidapi.h>

#include <mutex>

#include "signwright/kernel/utf8.hpp"

namespace signwright::devices {

namespace {

// hidapi returns wide strings (UTF-32 on Linux); Signwright speaks UTF-8.
std::string utf8(const wchar_t* text) {
  std::string out;
  if (text == nullptr) return out;
  for (; *text != 0; ++text) appendUtf8(out, static_cast<char32_t>(*text));
  return out;
}

// The functions of one backend library, resolved once. The library stays loaded for the life of
// the process (hidapi keeps global state that a dlclose would pull away from open devices).
struct HidApi {
  decltype(&::hid_init) init = nullptr;
  decltype(&::hid_enumerate) enumerate = nullptr;
  decltype(&::hid_free_enumeration) freeEnumeration = nullptr;
  decltype(&::hid_open_path) openPath = nullptr;
  decltype(&::hid_read_timeout) readTimeout = nullptr;
  decltype(&::hid_write) write = nullptr;
  decltype(&::hid_close) close = nullptr;
  decltype(&::hid_error) error = nullptr;
  std::mutex mutex;  // hidapi's enumeration and open are not thread-safe
  std::string loadError;
  bool ready = false;
};

template <typename Function>
bool resolve(void* library, const char* name, Function& function) {
  function = reinterpret_cast<Function>(::dlsym(library, name));
  return function != nullptr;
}

HidApi& api(HidBackend backend) {
  static HidApi apis[2];
  static std::once_flag once[2];
  const std::size_t slot = backend == HidBackend::Hidraw ? 0 : 1;
  HidApi& chosen = apis[slot];
  std::call_once(once[slot], [&] {
    const std::string name(hidBackendLibrary(backend));
    void* library = ::dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
      const char* reason = ::dlerror();
      chosen.loadError = "hid (" + std::string(hidBackendName(backend)) + "): cannot load " + name +
                         " (" + (reason != nullptr ? reason : "unknown reason") +
                         "); install libhidapi-" + std::string(hidBackendName(backend)) + "0";
      return;
    }
    const bool ok = resolve(library, "hid_init", chosen.init) &&
                    resolve(library, "hid_enumerate", chosen.enumerate) &&
                    resolve(library, "hid_free_enumeration", chosen.freeEnumeration) &&
                    resolve(library, "hid_open_path", chosen.openPath) &&
                    resolve(library, "hid_read_timeout", chosen.readTimeout) &&
                    resolve(library, "hid_write", chosen.write) &&
                    resolve(library, "hid_close", chosen.close) &&
                    resolve(library, "hid_error", chosen.error);
    if (!ok) {
      chosen.loadError = "hid: " + name + " lacks a hidapi function; it is not a hidapi library";
      return;
    }
    if (chosen.init() != 0) {
      chosen.loadError = "hid (" + std::string(hidBackendName(backend)) +
                         "): hid_init failed: " + utf8(chosen.error(nullptr));
      return;
    }
    chosen.ready = true;
  });
  return chosen;
}

class HidTransport final : public Transport {
 public:
  HidTransport(HidApi& hid, hid_device* device, std::string description)
      : hid_(hid), device_(device), description_(std::move(description)) {}
  ~HidTransport() override {
    std::lock_guard lock(hid_.mutex);
    hid_.close(device_);
  }

  Result<Received> read(std::span<std::uint8_t> buffer,
                        std::chrono::milliseconds timeout) noexcept override {
    if (buffer.empty()) return Error{description_ + ": read into an empty buffer"};
    const int count =
        hid_.readTimeout(device_, buffer.data(), buffer.size(), static_cast<int>(timeout.count()));
    if (count < 0) {
      return Error{description_ + ": disconnected (read failed: " + utf8(hid_.error(device_)) +
                   ")"};
    }
    if (count == 0) return Received{};
    return Received{static_cast<std::size_t>(count), steadyNow()};
  }

  Status write(std::span<const std::uint8_t> bytes) noexcept override {
    if (bytes.empty())
      return Error{description_ + ": an output report needs at least its report number"};
    const int count = hid_.write(device_, bytes.data(), bytes.size());
    if (count < 0) return Error{description_ + ": write failed: " + utf8(hid_.error(device_))};
    return {};
  }

  TransportKind kind() const noexcept override { return TransportKind::Hid; }
  const std::string& description() const noexcept override { return description_; }

 private:
  HidApi& hid_;
  hid_device* device_;
  std::string description_;
};

}  // namespace

std::string_view hidBackendName(HidBackend backend) {
  return backend == HidBackend::Libusb ? "libusb" : "hidraw";
}

std::optional<HidBackend> parseHidBackend(std::string_view name) {
  if (name == "hidraw") return HidBackend::Hidraw;
  if (name == "libusb") return HidBackend::Libusb;
  return std::nullopt;
}

std::string_view hidBackendLibrary(HidBackend backend) {
  return backend == HidBackend::Libusb ? "libhidapi-libusb.so.0" : "libhidapi-hidraw.so.0";
}

Status hidBackendAvailable(HidBackend backend) {
  HidApi& hid = api(backend);
  if (!hid.ready) return Error{hid.loadError};
  return {};
}

Result<std::vector<HidDeviceInfo>> enumerateHid(HidBackend backend, std::uint16_t vendorId,
                                                std::uint16_t productId) {
  HidApi& hid = api(backend);
  if (!hid.ready) return Error{hid.loadError};
  std::vector<HidDeviceInfo> devices;
  std::lock_guard lock(hid.mutex);
  hid_device_info* list = hid.enumerate(vendorId, productId);
  for (const hid_device_info* entry = list; entry != nullptr; entry = entry->next) {
    HidDeviceInfo info;
    info.path = entry->path != nullptr ? entry->path : "";
    info.vendorId = entry->vendor_id;
    info.productId = entry->product_id;
    info.releaseNumber = entry->release_number;
    info.serialNumber = utf8(entry->serial_number);
    info.manufacturer = utf8(entry->manufacturer_string);
    info.product = utf8(entry->product_string);
    info.interfaceNumber = entry->interface_number;
    info.usagePage = entry->usage_page;
    info.usage = entry->usage;
    devices.push_back(std::move(info));
  }
  if (list != nullptr) hid.freeEnumeration(list);
  return devices;
}

Result<std::unique_ptr<Transport>> openHid(HidBackend backend, const std::string& path) {
  HidApi& hid = api(backend);
  if (!hid.ready) return Error{hid.loadError};
  const std::string description = "hid " + path + " (" + std::string(hidBackendName(backend)) + ")";
  std::lock_guard lock(hid.mutex);
  hid_device* device = hid.openPath(path.c_str());
  if (device == nullptr) {
    const std::string reason = utf8(hid.error(nullptr));
    return Error{
        description + ": cannot open" + (reason.empty() ? "" : " (" + reason + ")") +
        "; check that the device is plugged in and that you may read it (udev rules for hidraw)"};
  }
  return std::unique_ptr<Transport>(std::make_unique<HidTransport>(hid, device, description));
}

}  // namespace signwright::devices
