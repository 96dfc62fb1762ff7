#pragma once
// What every Signwright glove driver plugin shares (devices/drivers/*): the InputDevice functions
// that do not depend on the protocol. A driver derives from GloveDriver and implements enumerate,
// open, read, close and hot-plug; calibration (calibration.hpp) and sample-to-posture
// (hand_observation.hpp) come from here, driven by the channel names the driver gives.
//
// The conventions a driver keeps (docs/devices.md):
//  - each sample value is a sensor reading as a fraction of its nominal range (NaN: the channel
//    has not been measured yet);
//  - sequence numbers count the packets the device sent since open(), decodable or not, so a
//    garbled packet shows as a gap;
//  - timestamps are the steady-clock time the transport read the bytes that completed the packet.

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "signwright/devices/calibration.hpp"
#include "signwright/devices/hand_observation.hpp"
#include "signwright/devices/hotplug.hpp"
#include "signwright/devices/simulated_transport.hpp"
#include "signwright/devices/simulators/simulated_gloves.hpp"
#include "signwright/kernel/plugin/input_device.hpp"

namespace signwright::devices {

// The value of a result, or `fallback` when it failed (for functions that answer no error).
template <typename T>
T valueOr(Result<T> result, T fallback) {
  return result.ok() ? std::move(result).value() : std::move(fallback);
}

// A FIFO of decoded samples waiting for room in the caller's buffer. Fixed capacity: a sample
// that does not fit is counted as lost (its sequence number then shows the gap).
class SampleQueue {
 public:
  static constexpr std::size_t kCapacity = 256;
  bool push(const plugin::DeviceSample& sample);
  bool pop(plugin::DeviceSample& sample);
  bool empty() const { return size_ == 0; }
  void clear() { head_ = size_ = 0; }
  std::size_t dropped() const { return dropped_; }

 private:
  std::array<plugin::DeviceSample, kCapacity> samples_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::size_t dropped_ = 0;
};

// The simulated devices a driver offers ("sim:..."), and whether each is plugged in: a simulated
// glove that was unplugged (the "unplugAfter" simulation option) is away for "replugAfter"
// seconds, during which it is not enumerated and cannot be opened, and hot-plug reports it gone
// and back. An unplug happens once per device; opening it again later runs normally.
class SimulatedDeviceRegistry {
 public:
  void add(plugin::DeviceDescription description);
  std::vector<plugin::DeviceDescription> present(std::int64_t now);
  const plugin::DeviceDescription* find(std::string_view id) const;
  // Whether the device can be opened now; an error says when it comes back.
  Status available(std::string_view id, std::int64_t now);
  void unplugged(std::string_view id, std::int64_t now, double replugAfter);
  bool unplugConsumed(std::string_view id) const;
  // Arrivals and removals since the last call (the first call reports every present device).
  std::vector<plugin::HotplugEvent> poll(std::int64_t now);

 private:
  struct Entry {
    plugin::DeviceDescription description;
    std::int64_t awayUntil = 0;
    bool unplugConsumed = false;
  };
  std::vector<Entry> entries_;
  HotplugEventQueue events_;
};

class GloveDriver : public plugin::InputDevice {
 public:
  // The context's configuration (the metadata's defaults, checked by the host) is the default of
  // every open() option it names; its rules check those options.
  explicit GloveDriver(const plugin::PluginContext& context)
      : driverId_(context.id),
        configuration_(context.configuration),
        rules_(context.configurationRules) {}

 protected:
  const std::string& driverId() const { return driverId_; }
  // The plugin configuration (what enumerate and hot-plug go by).
  const nlohmann::ordered_json& configuration() const { return configuration_; }
  // The plugin configuration with an open call's options over it, each option a configuration
  // key declares a rule for checked by it (the error names the option and what it takes). The
  // configuration's keys are then present and valid: drivers read them without fallbacks.
  Result<nlohmann::ordered_json> settings(const nlohmann::ordered_json& options) const;
  // Drivers call this from doOpen with the opened device's channels (resets the calibration to
  // the default maps).
  void prepareChannels(const std::vector<std::string>& channels);
  // The simulation options of an open call ({"simulation": {...}}), or the defaults.
  static Result<SimulationOptions> simulationOptions(const nlohmann::ordered_json& settings);

  // Typed open options that are not configuration keys; the error names the option and what it
  // takes.
  static Result<double> number(const nlohmann::ordered_json& settings, const char* key,
                               double fallback, double low, double high);
  static Result<bool> boolean(const nlohmann::ordered_json& settings, const char* key,
                              bool fallback);
  static Result<std::string> text(const nlohmann::ordered_json& settings, const char* key,
                                  std::string fallback);

  // A transport replaying a recorded session when the settings ask for one ("trace": path,
  // "replay": "realtime" or "fast"); nullptr when they do not.
  static Result<std::unique_ptr<Transport>> replayTransport(const nlohmann::ordered_json& settings,
                                                            TransportKind kind);
  // Wraps `transport` so that the session is recorded when the settings ask for it ("record":
  // path); saveRecording() (from doClose) writes the file.
  std::unique_ptr<Transport> recordIfAsked(std::unique_ptr<Transport> transport,
                                           const nlohmann::ordered_json& settings,
                                           const std::string& device);
  Status saveRecording();

 private:
  std::vector<plugin::CalibrationPose> doCalibrationPoses() const noexcept override;
  Result<nlohmann::ordered_json> doCalibrate(
      std::span<const plugin::CalibrationRecording> recordings) noexcept override;
  Status doApplyCalibration(const nlohmann::ordered_json& calibration) noexcept override;
  Status doToPosture(const plugin::DeviceSample& sample, Posture& posture) const noexcept override;

  std::string driverId_;
  nlohmann::ordered_json configuration_;
  plugin::SettingRules rules_;
  std::string recordPath_;
  RecordingTransport* recorder_ = nullptr;  // inside the open transport, when recording
  std::vector<std::string> channels_;
  ChannelCalibrator calibrator_;
  GloveMapping mapping_;
};

}  // namespace signwright::devices
