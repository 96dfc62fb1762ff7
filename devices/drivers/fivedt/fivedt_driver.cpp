// The 5DT Data Glove Ultra driver: 64-byte HID reports (codecs/fivedt.hpp) through hidapi.
//
// Device ids: a hidapi path ("/dev/hidraw3"; "1-2:1.0" with the libusb backend), or sim:5dt (14
// sensors, right), sim:5dt-left (14, left), sim:5dt-5 (5 sensors, right): simulated gloves behind
// the same transport seam. Open options: hidBackend, trace/replay/record (with "product": the USB
// product id of the recorded glove, default 0x0000 = 14 sensors, right), simulation.
#include <algorithm>
#include <map>
#include <memory>
#include <string>

#include "signwright/devices/codecs/fivedt.hpp"
#include "signwright/devices/glove_driver.hpp"
#include "signwright/devices/hid_transport.hpp"
#include "signwright/devices/hotplug.hpp"
#include "signwright/devices/simulated_transport.hpp"
#include "signwright/devices/simulators/simulated_gloves.hpp"
#include "signwright/devices/usb_transport.hpp"
#include "signwright/kernel/plugin/export.hpp"

namespace signwright::devices {
namespace {

using nlohmann::ordered_json;
using namespace plugin;

constexpr double kNominalRate = 75.0;  // reports per second (the Ultra samples at 75 Hz or more)

DeviceDescription describe(std::string id, const FiveDtProduct& product, std::string transport,
                           std::string suffix = {}) {
  return {std::move(id), fiveDtProductName(product) + suffix, std::move(transport),
          fiveDtChannels(product), kNominalRate};
}

class FiveDtDriver final : public GloveDriver {
 public:
  explicit FiveDtDriver(const PluginContext& context) : GloveDriver(context, TransportKind::Hid) {
    addSimulated(
        describe("sim:5dt", {Side::Right, 14, FiveDtLink::Wired}, "simulated", " (simulated)"));
    addSimulated(
        describe("sim:5dt-left", {Side::Left, 14, FiveDtLink::Wired}, "simulated", " (simulated)"));
    addSimulated(
        describe("sim:5dt-5", {Side::Right, 5, FiveDtLink::Wired}, "simulated", " (simulated)"));
  }

 private:
  static HidBackend backend(const ordered_json& s) {
    return parseHidBackend(s.at("hidBackend").get<std::string>()).value_or(HidBackend::Hidraw);
  }

  std::vector<DeviceDescription> hidGloves(HidBackend which) {
    std::vector<DeviceDescription> gloves;
    auto devices = enumerateHid(which, kFiveDtVendorId);
    if (!devices.ok()) return gloves;
    for (const HidDeviceInfo& info : *devices) {
      const std::string serial = info.serialNumber.empty() ? "" : " #" + info.serialNumber;
      gloves.push_back(describe(info.path, decodeFiveDtProduct(info.productId), "hid", serial));
    }
    return gloves;
  }

  std::vector<DeviceDescription> connectedDevices() override {
    return hidGloves(backend(configuration()));
  }

  Result<DeviceDescription> openDevice(const std::string& id, const ordered_json& s) override {
    auto opened = openTransport(id, s);
    if (!opened.ok()) return opened.error();
    if (opened->source == TransportSource::Replay) {
      auto product = number(s, "product", 0, 0, 0xFFFF);
      if (!product.ok()) return product.error();
      product_ = decodeFiveDtProduct(static_cast<std::uint16_t>(*product));
      description_ = describe(id, product_, "hid", replayedFrom(s));
    }
    transport_ = std::move(opened->transport);
    sequence_ = 0;
    prepareChannels(description_.channels);
    return description_;
  }

  // The simulated glove behind the HID seam: the driver reads its reports as hidapi's.
  Result<std::unique_ptr<Transport>> openSimulated(const DeviceDescription& device,
                                                   SimulationOptions simulation,
                                                   const ordered_json&) override {
    product_ = {sideOf(device), static_cast<std::uint8_t>(device.channels.size()),
                FiveDtLink::Wired};
    description_ = device;
    if (simulation.rate > 0.0) description_.sampleRate = simulation.rate;
    return std::unique_ptr<Transport>(std::make_unique<SimulatedTransport>(
        std::make_unique<FiveDtModel>(product_, std::move(simulation)), Pace::RealTime,
        "simulated 5DT glove " + device.id, TransportKind::Hid));
  }

  Result<std::unique_ptr<Transport>> openConnected(const std::string& id,
                                                   const ordered_json& s) override {
    const HidBackend which = backend(s);
    auto devices = enumerateHid(which, kFiveDtVendorId);
    if (!devices.ok()) return devices.error();
    const auto found = std::find_if(devices->begin(), devices->end(),
                                    [&](const HidDeviceInfo& d) { return d.path == id; });
    if (found == devices->end())
      return Error{"no 5DT glove at '" + id + "' (vendor 0x5d70); `signwright devices` lists them"};
    product_ = decodeFiveDtProduct(found->productId);
    auto opened = openHid(which, id);
    if (!opened.ok()) return opened.error();
    description_ = describe(id, product_, "hid",
                            found->serialNumber.empty() ? "" : " #" + found->serialNumber);
    return std::unique_ptr<Transport>(std::move(opened).value());
  }

  Result<std::size_t> doRead(std::span<DeviceSample> samples,
                             std::uint32_t timeoutMilliseconds) noexcept override {
    return readReports(
        *transport_, report_, samples, timeoutMilliseconds, sequence_,
        [&](std::span<const std::uint8_t> report, DeviceSample& sample) {
          FiveDtValues values{};
          if (decodeFiveDtReport(report, product_.sensors, values) != FiveDtReportStatus::Ok)
            return false;
          sample.channelCount = product_.sensors;
          for (std::size_t s = 0; s < product_.sensors; ++s) {
            sample.values[s] = static_cast<float>(values[fiveDtSensorIndex(product_.sensors, s)]) /
                               kFiveDtMaxValue;
          }
          return true;
        });
  }

  Status doClose() noexcept override {
    Status saved = saveRecording();
    transport_.reset();
    return saved;
  }

  // libusb says when something changed (where it has hot-plug callbacks); hidapi's list says what
  // the gloves are.
  std::vector<HotplugEvent> connectedChanges() override {
    const std::string mode = configuration().at("hotplug").get<std::string>();
    if (!monitorTried_ && mode != "poll") {
      monitorTried_ = true;
      if (auto context = UsbContext::create(); context.ok()) {
        if (auto monitor = UsbHotplugMonitor::create(*context, {kFiveDtVendorId, 0, 0});
            monitor.ok()) {
          monitor_ = std::move(monitor).value();
        }
      }
    }
    bool changed = true;
    if (monitor_ && monitor_->usesCallbacks()) changed = !monitor_->poll().empty() || firstPoll_;
    firstPoll_ = false;
    if (!changed) return {};
    return GloveDriver::connectedChanges();
  }

  std::unique_ptr<Transport> transport_;
  FiveDtProduct product_;
  DeviceDescription description_;  // of the device being opened, then open
  std::uint64_t sequence_ = 0;
  std::array<std::uint8_t, 2 * kFiveDtReportSize>
      report_{};  // room to notice a report that is too long
  std::unique_ptr<UsbHotplugMonitor> monitor_;
  bool monitorTried_ = false;
  bool firstPoll_ = true;
};

}  // namespace
}  // namespace signwright::devices

SIGNWRIGHT_PLUGIN_INPUT_DEVICE(
    signwright::devices::createGloveDriver<signwright::devices::FiveDtDriver>)
