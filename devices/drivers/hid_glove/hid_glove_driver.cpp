// The generic HID glove driver: any glove whose input report a report map file describes
// (codecs/hid_report_map.hpp). Maps come from the plugin's data folder (bundled examples) and the
// "mapDirectory" configuration.
//
// Device ids: a hidapi path of a device some map matches (by vendor and product id), or
// "sim:hid-glove" (the first bundled map, simulated). Open options: hidBackend, map (a report map
// file to use instead of matching), trace/replay/record, simulation.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "signwright/devices/codecs/hid_report_map.hpp"
#include "signwright/devices/glove_driver.hpp"
#include "signwright/devices/hid_transport.hpp"
#include "signwright/devices/hotplug.hpp"
#include "signwright/devices/simulated_transport.hpp"
#include "signwright/devices/simulators/simulated_gloves.hpp"
#include "signwright/kernel/plugin/export.hpp"

namespace signwright::devices {
namespace {

using nlohmann::ordered_json;
using namespace plugin;
namespace fs = std::filesystem;

constexpr const char* kSimulatedId = "sim:hid-glove";

Result<HidReportMap> loadMap(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return Error{path.string() + ": cannot be read"};
  std::ostringstream text;
  text << in.rdbuf();
  auto map = parseHidReportMap(text.str());
  if (!map.ok()) {
    std::string message;
    std::istringstream lines(map.error().message);
    for (std::string line; std::getline(lines, line);)
      message += (message.empty() ? "" : "\n") + path.string() + ": " + line;
    return Error{message};
  }
  return map;
}

std::vector<HidReportMap> loadMaps(const fs::path& directory, std::vector<std::string>& problems) {
  std::vector<HidReportMap> maps;
  std::error_code ec;
  std::vector<fs::path> files;
  for (fs::directory_iterator it(directory, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".json") files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    auto map = loadMap(file);
    if (map.ok()) {
      maps.push_back(std::move(map).value());
    } else {
      problems.push_back(map.error().message);
    }
  }
  return maps;
}

class HidGloveDriver final : public GloveDriver {
 public:
  explicit HidGloveDriver(const PluginContext& context) : GloveDriver(context, TransportKind::Hid) {
    maps_ = loadMaps(context.dataDirectory, problems_);
    const std::string extra = configuration().at("mapDirectory").get<std::string>();
    if (!extra.empty()) {
      for (HidReportMap& map : loadMaps(extra, problems_)) maps_.push_back(std::move(map));
    }
    if (!maps_.empty()) {
      addSimulated({kSimulatedId, maps_.front().name + " (simulated)", "simulated",
                    maps_.front().channels(), maps_.front().sampleRate});
    }
  }

 private:
  static HidBackend backend(const ordered_json& s) {
    return parseHidBackend(s.at("hidBackend").get<std::string>()).value_or(HidBackend::Hidraw);
  }

  const HidReportMap* mapFor(std::uint16_t vendor, std::uint16_t product) const {
    for (const HidReportMap& map : maps_) {
      if (map.vendorId == vendor && map.productId == product) return &map;
    }
    return nullptr;
  }

  std::vector<DeviceDescription> gloves(HidBackend which) {
    std::vector<DeviceDescription> found;
    auto devices = enumerateHid(which);
    if (!devices.ok()) return found;
    for (const HidDeviceInfo& info : *devices) {
      if (const HidReportMap* map = mapFor(info.vendorId, info.productId)) {
        found.push_back({info.path, map->name, "hid", map->channels(), map->sampleRate});
      }
    }
    return found;
  }

  std::vector<DeviceDescription> connectedDevices() override {
    return gloves(backend(configuration()));
  }

  Result<DeviceDescription> openDevice(const std::string& id, const ordered_json& s) override {
    auto mapPath = text(s, "map", "");
    if (!mapPath.ok()) return mapPath.error();
    chosen_.reset();
    if (!mapPath->empty()) {
      auto map = loadMap(*mapPath);
      if (!map.ok()) return map.error();
      chosen_ = std::move(map).value();
    }
    auto opened = openTransport(id, s);
    if (!opened.ok()) return opened.error();
    if (opened->source == TransportSource::Replay && !chosen_) {
      if (maps_.empty())
        return Error{"replaying a HID glove needs its report map (the \"map\" option)"};
      chosen_ = maps_.front();
    }
    const bool simulated = opened->source == TransportSource::Simulated;
    map_ = std::move(*chosen_);
    transport_ = std::move(opened->transport);
    report_.assign(std::max<std::size_t>(map_.reportSize * 2, 64), 0);
    sequence_ = 0;
    DeviceDescription description{id, map_.name + (simulated ? " (simulated)" : ""),
                                  simulated ? "simulated" : "hid", map_.channels(),
                                  map_.sampleRate};
    prepareChannels(description.channels);
    return description;
  }

  // The simulated glove drives the map given with "map", else the first bundled one.
  Result<std::unique_ptr<Transport>> openSimulated(const DeviceDescription& device,
                                                   SimulationOptions simulation,
                                                   const ordered_json&) override {
    if (!chosen_) chosen_ = maps_.front();
    return std::unique_ptr<Transport>(std::make_unique<SimulatedTransport>(
        std::make_unique<HidGloveModel>(*chosen_, std::move(simulation)), Pace::RealTime,
        "simulated HID glove " + device.id, TransportKind::Hid));
  }

  Result<std::unique_ptr<Transport>> openConnected(const std::string& id,
                                                   const ordered_json& s) override {
    const HidBackend which = backend(s);
    if (!chosen_) {
      auto devices = enumerateHid(which);
      if (!devices.ok()) return devices.error();
      for (const HidDeviceInfo& info : *devices) {
        if (info.path != id) continue;
        if (const HidReportMap* map = mapFor(info.vendorId, info.productId)) chosen_ = *map;
      }
      if (!chosen_)
        return Error{"no report map describes the HID device at '" + id +
                     "' (add one to the mapDirectory)"};
    }
    auto opened = openHid(which, id);
    if (!opened.ok()) return opened.error();
    return std::unique_ptr<Transport>(std::move(opened).value());
  }

  // A report that is not this glove's (another report id, a short one) is a gap downstream.
  Result<std::size_t> doRead(std::span<DeviceSample> samples,
                             std::uint32_t timeoutMilliseconds) noexcept override {
    return readReports(*transport_, report_, samples, timeoutMilliseconds, sequence_,
                       [&](std::span<const std::uint8_t> report, DeviceSample& sample) {
                         if (decodeHidReport(map_, report, sample.values) != HidReportStatus::Ok)
                           return false;
                         sample.channelCount = static_cast<std::uint16_t>(map_.fields.size());
                         return true;
                       });
  }

  Status doClose() noexcept override {
    Status saved = saveRecording();
    transport_.reset();
    return saved;
  }

  std::vector<HidReportMap> maps_;
  std::vector<std::string> problems_;
  HidReportMap map_;
  std::optional<HidReportMap> chosen_;  // the map of the device being opened
  std::unique_ptr<Transport> transport_;
  std::vector<std::uint8_t> report_;
  std::uint64_t sequence_ = 0;
};

}  // namespace
}  // namespace signwright::devices

SIGNWRIGHT_PLUGIN_INPUT_DEVICE(
    signwright::devices::createGloveDriver<signwright::devices::HidGloveDriver>)
