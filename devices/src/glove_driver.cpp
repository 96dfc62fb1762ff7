#include "signwright/devices/glove_driver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace signwright::devices {

namespace {
// What `simulated` answers followed by what `connected` answers; nothing when either throws.
template <typename Simulated, typename Connected>
auto simulatedThenConnected(const char* what, Simulated&& simulated, Connected&& connected) noexcept
    -> decltype(simulated()) {
  using Items = decltype(simulated());
  return valueOr(plugin::guarded(what,
                                 [&]() -> Result<Items> {
                                   Items items = simulated();
                                   for (auto& item : connected()) items.push_back(std::move(item));
                                   return items;
                                 }),
                 Items{});
}

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}
}  // namespace

// ---- SampleQueue -------------------------------------------------------------------------------

bool SampleQueue::push(const plugin::DeviceSample& sample) {
  if (size_ == kCapacity) {
    ++dropped_;
    return false;
  }
  samples_[(head_ + size_) % kCapacity] = sample;
  ++size_;
  return true;
}

bool SampleQueue::pop(plugin::DeviceSample& sample) {
  if (size_ == 0) return false;
  sample = samples_[head_];
  head_ = (head_ + 1) % kCapacity;
  --size_;
  return true;
}

// ---- SimulatedDeviceRegistry -------------------------------------------------------------------

void SimulatedDeviceRegistry::add(plugin::DeviceDescription description) {
  entries_.push_back({std::move(description), 0, false});
}

std::vector<plugin::DeviceDescription> SimulatedDeviceRegistry::present(std::int64_t now) {
  std::vector<plugin::DeviceDescription> devices;
  for (const Entry& entry : entries_) {
    if (now >= entry.awayUntil) devices.push_back(entry.description);
  }
  return devices;
}

const plugin::DeviceDescription* SimulatedDeviceRegistry::find(std::string_view id) const {
  for (const Entry& entry : entries_) {
    if (entry.description.id == id) return &entry.description;
  }
  return nullptr;
}

Status SimulatedDeviceRegistry::available(std::string_view id, std::int64_t now) {
  for (const Entry& entry : entries_) {
    if (entry.description.id != id) continue;
    if (now >= entry.awayUntil) return {};
    const double seconds = static_cast<double>(entry.awayUntil - now) * 1e-9;
    return Error{"'" + std::string(id) + "' is unplugged (simulated); it comes back in " +
                 std::to_string(static_cast<int>(std::ceil(seconds * 1000))) + " ms"};
  }
  return Error{"no simulated device '" + std::string(id) + "'"};
}

void SimulatedDeviceRegistry::unplugged(std::string_view id, std::int64_t now, double replugAfter) {
  for (Entry& entry : entries_) {
    if (entry.description.id != id) continue;
    entry.awayUntil = now + static_cast<std::int64_t>(replugAfter * 1e9);
    entry.unplugConsumed = true;
  }
}

bool SimulatedDeviceRegistry::unplugConsumed(std::string_view id) const {
  for (const Entry& entry : entries_) {
    if (entry.description.id == id) return entry.unplugConsumed;
  }
  return false;
}

std::vector<plugin::HotplugEvent> SimulatedDeviceRegistry::poll(std::int64_t now) {
  std::vector<std::string> keys;
  for (const plugin::DeviceDescription& device : present(now)) keys.push_back(device.id);
  events_.reconcile(keys);
  std::vector<plugin::HotplugEvent> events;
  for (const KeyedHotplugEvent& event : events_.take()) {
    if (const plugin::DeviceDescription* device = find(event.key))
      events.push_back({event.kind, *device});
  }
  return events;
}

// ---- GloveDriver -------------------------------------------------------------------------------

void GloveDriver::prepareChannels(const std::vector<std::string>& channels) {
  channels_ = channels;
  mapping_ = GloveMapping::build(channels_);
  auto calibrator = ChannelCalibrator::build(defaultCalibration(channels_), channels_);
  calibrator_ = calibrator.ok() ? std::move(calibrator).value() : ChannelCalibrator{};
}

Result<SimulationOptions> GloveDriver::simulationOptions(const nlohmann::ordered_json& settings) {
  return plugin::guarded("simulation", [&]() -> Result<SimulationOptions> {
    return parseSimulationOptions(settings.contains("simulation") ? settings["simulation"]
                                                                  : nlohmann::ordered_json());
  });
}

Result<nlohmann::ordered_json> GloveDriver::settings(const nlohmann::ordered_json& options) const {
  nlohmann::ordered_json merged =
      configuration_.is_object() ? configuration_ : nlohmann::ordered_json::object();
  if (!options.is_object()) return merged;
  for (const auto& [key, value] : options.items()) {
    if (const auto rule = rules_.find(key); rule != rules_.end()) {
      if (auto problem = plugin::settingProblem(rule->second, value))
        return Error{key + ": " + *problem};
    }
    merged[key] = value;
  }
  return merged;
}

Result<double> GloveDriver::number(const nlohmann::ordered_json& settings, const char* key,
                                   double fallback, double low, double high) {
  const auto found = settings.find(key);
  if (found == settings.end() || found->is_null()) return fallback;
  if (!found->is_number() || !std::isfinite(found->get<double>()) || found->get<double>() < low ||
      found->get<double>() > high) {
    return Error{std::string(key) + ": a number in [" + formatNumber(low) + ", " +
                 formatNumber(high) + "]"};
  }
  return found->get<double>();
}

Result<std::string> GloveDriver::text(const nlohmann::ordered_json& settings, const char* key,
                                      std::string fallback) {
  const auto found = settings.find(key);
  if (found == settings.end() || found->is_null()) return fallback;
  if (!found->is_string()) return Error{std::string(key) + ": a string"};
  return found->get<std::string>();
}

Result<plugin::DeviceDescription> GloveDriver::doOpen(
    std::string_view deviceId, const nlohmann::ordered_json& options) noexcept {
  return plugin::guarded("open", [&]() -> Result<plugin::DeviceDescription> {
    auto checked = settings(options);
    if (!checked.ok()) return checked.error();
    return openDevice(std::string(deviceId), *checked);
  });
}

std::vector<plugin::DeviceDescription> GloveDriver::doEnumerate() noexcept {
  return simulatedThenConnected(
      "enumerate", [&] { return simulated_.present(steadyNow()); },
      [&] { return connectedDevices(); });
}

std::vector<plugin::HotplugEvent> GloveDriver::doPollHotplug() noexcept {
  return simulatedThenConnected(
      "pollHotplug", [&] { return simulated_.poll(steadyNow()); },
      [&] { return connectedChanges(); });
}

std::vector<plugin::HotplugEvent> GloveDriver::connectedChanges() {
  std::vector<std::string> keys;
  for (plugin::DeviceDescription& device : connectedDevices()) {
    keys.push_back(device.id);
    known_[device.id] = std::move(device);
  }
  present_.reconcile(keys);
  std::vector<plugin::HotplugEvent> events;
  for (const KeyedHotplugEvent& event : present_.take()) {
    const auto found = known_.find(event.key);
    if (found == known_.end()) continue;
    events.push_back({event.kind, found->second});
    if (event.kind == plugin::HotplugKind::Removed) known_.erase(found);
  }
  return events;
}

void GloveDriver::addSimulated(plugin::DeviceDescription description) {
  simulated_.add(std::move(description));
}

Result<GloveDriver::OpenedTransport> GloveDriver::openTransport(
    const std::string& id, const nlohmann::ordered_json& settings) {
  OpenedTransport opened;
  simulatedId_.clear();
  auto replay = replayTransport(settings);
  if (!replay.ok()) return replay.error();
  opened.transport = std::move(replay).value();
  if (opened.transport) {
    opened.source = TransportSource::Replay;
  } else if (const plugin::DeviceDescription* simulated = simulated_.find(id)) {
    if (Status available = simulated_.available(id, steadyNow()); !available)
      return available.error();
    auto simulation = simulationOptions(settings);
    if (!simulation.ok()) return simulation.error();
    if (simulated_.unplugConsumed(id)) simulation->unplugAfter.reset();
    const double replugAfter = simulation->replugAfter;
    auto transport = openSimulated(*simulated, std::move(simulation).value(), settings);
    if (!transport.ok()) return transport.error();
    opened.transport = std::move(transport).value();
    opened.source = TransportSource::Simulated;
    opened.simulated = simulated;
    simulatedId_ = id;
    replugAfter_ = replugAfter;
  } else {
    auto transport = openConnected(id, settings);
    if (!transport.ok()) return transport.error();
    opened.transport = std::move(transport).value();
  }
  const std::size_t dot = driverId_.rfind('.');
  const std::string shortName = dot == std::string::npos ? driverId_ : driverId_.substr(dot + 1);
  opened.transport = recordIfAsked(std::move(opened.transport), settings, shortName + " " + id);
  return opened;
}

void GloveDriver::deviceLost() {
  if (!simulatedId_.empty()) simulated_.unplugged(simulatedId_, steadyNow(), replugAfter_);
}

Side GloveDriver::sideOf(const plugin::DeviceDescription& device) {
  return !device.channels.empty() && device.channels.front().front() == 'l' ? Side::Left
                                                                            : Side::Right;
}

std::string GloveDriver::replayedFrom(const nlohmann::ordered_json& settings) {
  return " (replayed from " + settings.at("trace").get<std::string>() + ")";
}

Result<std::unique_ptr<Transport>> GloveDriver::replayTransport(
    const nlohmann::ordered_json& settings) const {
  auto path = text(settings, "trace", "");
  if (!path.ok()) return path.error();
  if (path->empty()) return std::unique_ptr<Transport>();
  auto replay = text(settings, "replay", "realtime");
  if (!replay.ok()) return replay.error();
  if (*replay != "realtime" && *replay != "fast") return Error{"replay: \"realtime\" or \"fast\""};
  auto trace = readTraceFile(*path);
  if (!trace.ok()) return trace.error();
  const Pace pace = *replay == "fast" ? Pace::AsFastAsPossible : Pace::RealTime;
  return std::unique_ptr<Transport>(std::make_unique<SimulatedTransport>(
      std::make_unique<TraceModel>(std::move(trace).value()), pace, "trace " + *path, kind_));
}

std::unique_ptr<Transport> GloveDriver::recordIfAsked(std::unique_ptr<Transport> transport,
                                                      const nlohmann::ordered_json& settings,
                                                      const std::string& device) {
  recorder_ = nullptr;
  recordPath_.clear();
  auto path = text(settings, "record", "");
  if (!path.ok() || path->empty()) return transport;
  auto recording = std::make_unique<RecordingTransport>(std::move(transport), device,
                                                        "recorded by " + driverId_);
  recorder_ = recording.get();
  recordPath_ = *path;
  return recording;
}

Status GloveDriver::saveRecording() {
  if (recorder_ == nullptr) return {};
  Status written = writeTraceFile(recordPath_, recorder_->trace());
  recorder_ = nullptr;
  return written;
}

// ---- SerialGloveDriver -------------------------------------------------------------------------

std::vector<plugin::DeviceDescription> SerialGloveDriver::connectedDevices() {
  std::vector<plugin::DeviceDescription> devices;
  for (const SerialPortInfo& port : listSerialPorts()) devices.push_back(portDescription(port));
  return devices;
}

std::vector<plugin::HotplugEvent> SerialGloveDriver::connectedChanges() {
  std::vector<plugin::HotplugEvent> events;
  for (const SerialPortEvent& event : pollSerialPorts(ports_))
    events.push_back({event.kind, portDescription(event.port)});
  return events;
}

Result<std::unique_ptr<Transport>> SerialGloveDriver::openSimulated(
    const plugin::DeviceDescription& device, SimulationOptions simulation,
    const nlohmann::ordered_json& settings) {
  const std::uint32_t deviceBaud = simulation.baud;
  auto bridge = PtyBridge::start(simulatedModel(device, std::move(simulation)),
                                 {.deviceBaud = deviceBaud, .paceToBaud = true});
  if (!bridge.ok()) return bridge.error();
  bridge_ = std::move(bridge).value();
  return SerialGloveDriver::openConnected(bridge_->devicePath(), settings);
}

Result<std::unique_ptr<Transport>> SerialGloveDriver::openConnected(
    const std::string& id, const nlohmann::ordered_json& settings) {
  auto serial =
      SerialTransport::open({.path = id, .baud = settings.at("baud").get<std::uint32_t>()});
  if (!serial.ok()) return serial.error();
  return std::unique_ptr<Transport>(std::move(serial).value());
}

std::vector<plugin::CalibrationPose> GloveDriver::doCalibrationPoses() const noexcept {
  try {
    return bundledCalibrationPoses().poses;
  } catch (...) {
    return {};
  }
}

Result<nlohmann::ordered_json> GloveDriver::doCalibrate(
    std::span<const plugin::CalibrationRecording> recordings) noexcept {
  return plugin::guarded("calibrate", [&]() -> Result<nlohmann::ordered_json> {
    auto fit = fitCalibration(channels_, recordings);
    if (!fit.ok()) return fit.error();
    fit->profile.device = driverId_ + ":" + device().id;
    auto calibrator = ChannelCalibrator::build(fit->profile, channels_);
    if (!calibrator.ok()) return calibrator.error();
    calibrator_ = std::move(calibrator).value();
    return calibrationToJson(fit->profile);
  });
}

Status GloveDriver::doApplyCalibration(const nlohmann::ordered_json& calibration) noexcept {
  return plugin::guarded("applyCalibration", [&]() -> Status {
    auto profile = calibrationFromJson(calibration);
    if (!profile.ok()) return profile.error();
    auto calibrator = ChannelCalibrator::build(*profile, channels_);
    if (!calibrator.ok()) return calibrator.error();
    calibrator_ = std::move(calibrator).value();
    return {};
  });
}

Status GloveDriver::doToPosture(const plugin::DeviceSample& sample,
                                Posture& posture) const noexcept {
  std::array<float, plugin::kMaxDeviceChannels> degrees{};
  const std::size_t n = std::min<std::size_t>(sample.channelCount, channels_.size());
  calibrator_.apply({sample.values.data(), n}, {degrees.data(), n});
  GlovePostureJob job;
  job.degrees = {degrees.data(), n};
  job.mapping = &mapping_;
  job.posture = &posture;
  if (!job.Run())
    return Error{"toPosture: the sample could not be solved (a reading is not finite?)"};
  return {};
}

}  // namespace signwright::devices
