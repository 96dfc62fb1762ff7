#pragma once
// What every Signwright glove driver plugin shares (devices/drivers/*): the InputDevice functions
// that do not depend on the protocol. Enumeration and hot-plug (the simulated gloves and the
// driver's connectedDevices), the checked settings of an open call and the one way to the device
// (openTransport: a replayed trace, a simulated glove or the real device, recorded when asked)
// are here; a driver implements openDevice, the transports of its simulated and real devices, read
// and close. Calibration (calibration.hpp) and sample-to-posture (hand_observation.hpp) come from
// here too, driven by the channel names the driver gives. A serial glove derives from
// SerialGloveDriver, which lists the serial ports and runs simulated gloves on a pseudo-terminal.
//
// The conventions a driver keeps (docs/devices.md):
//  - each sample value is a sensor reading as a fraction of its nominal range (NaN: the channel
//    has not been measured yet);
//  - sequence numbers count the packets the device sent since open(), decodable or not, so a
//    garbled packet shows as a gap;
//  - timestamps are the steady-clock time the transport read the bytes that completed the packet.

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "signwright/devices/calibration.hpp"
#include "signwright/devices/hand_observation.hpp"
#include "signwright/devices/hotplug.hpp"
#include "signwright/devices/pty_bridge.hpp"
#include "signwright/devices/serial_transport.hpp"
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
  // every open() option it names; its rules check those options. `kind`: what the driver's devices
  // are reached through (a replayed trace is read as one of them).
  GloveDriver(const plugin::PluginContext& context, TransportKind kind)
      : driverId_(context.id),
        configuration_(context.configuration),
        rules_(context.configurationRules),
        kind_(kind) {}

 protected:
  // How an open call reaches its device (openTransport).
  enum class TransportSource { Replay, Simulated, Device };
  struct OpenedTransport {
    std::unique_ptr<Transport> transport;  // recording the session when the settings ask
    TransportSource source = TransportSource::Device;
    const plugin::DeviceDescription* simulated = nullptr;  // the simulated glove's description
  };

  // Opens `id` with `settings` (the configuration with the open call's options over it, checked),
  // answering the opened device. Runs guarded: what it throws comes back as an "open: " error.
  virtual Result<plugin::DeviceDescription> openDevice(const std::string& id,
                                                       const nlohmann::ordered_json& settings) = 0;
  // The transport to the simulated glove `device` running `simulation` (the "simulation" open
  // option, its unplug left out when the glove was unplugged once already).
  virtual Result<std::unique_ptr<Transport>> openSimulated(
      const plugin::DeviceDescription& device, SimulationOptions simulation,
      const nlohmann::ordered_json& settings) = 0;
  // The transport to the real device `id`.
  virtual Result<std::unique_ptr<Transport>> openConnected(
      const std::string& id, const nlohmann::ordered_json& settings) = 0;
  // The real devices of this driver that are connected now.
  virtual std::vector<plugin::DeviceDescription> connectedDevices() = 0;
  // Arrivals and removals of real devices since the last call. By default connectedDevices()
  // against the last call's (a removed device keeps the description it arrived with).
  virtual std::vector<plugin::HotplugEvent> connectedChanges();

  // The one way from an open call to the device: the recorded session when the settings say
  // "trace", else the simulated glove of that id (an error while it is unplugged), else the real
  // device; wrapped in a recorder when they say "record" (saveRecording writes it).
  Result<OpenedTransport> openTransport(const std::string& id,
                                        const nlohmann::ordered_json& settings);
  // A read failed: the simulated glove that is open, if one is, is unplugged for its replugAfter.
  void deviceLost();
  // A simulated glove the driver offers ("sim:..."); drivers add them from their constructor.
  void addSimulated(plugin::DeviceDescription description);

  const std::string& driverId() const { return driverId_; }
  // The plugin configuration (what enumerate and hot-plug go by).
  const nlohmann::ordered_json& configuration() const { return configuration_; }
  // Drivers call this from openDevice with the opened device's channels (resets the calibration to
  // the default maps).
  void prepareChannels(const std::vector<std::string>& channels);
  // The simulation options of an open call ({"simulation": {...}}), or the defaults.
  static Result<SimulationOptions> simulationOptions(const nlohmann::ordered_json& settings);

  // Typed open options that are not configuration keys; the error names the option and what it
  // takes.
  static Result<double> number(const nlohmann::ordered_json& settings, const char* key,
                               double fallback, double low, double high);
  static Result<std::string> text(const nlohmann::ordered_json& settings, const char* key,
                                  std::string fallback);

  // One sample per report read from `transport` (HID gloves), the first read waiting at most
  // `timeoutMilliseconds`. `decode(report, sample)` fills the sample's values and channel count
  // and answers false for a report the glove cannot use (its sequence number is skipped: a gap
  // downstream). A failed read answers the samples read before it (the error comes back on the
  // next read), else the error (deviceLost).
  template <typename Decode>
  Result<std::size_t> readReports(Transport& transport, std::span<std::uint8_t> report,
                                  std::span<plugin::DeviceSample> samples,
                                  std::uint32_t timeoutMilliseconds, std::uint64_t& sequence,
                                  Decode&& decode) {
    std::size_t count = 0;
    auto wait = std::chrono::milliseconds(timeoutMilliseconds);
    while (count < samples.size()) {
      auto received = transport.read(report, wait);
      if (!received.ok()) {
        if (count > 0) return count;
        deviceLost();
        return received.error();
      }
      if (received->size == 0) break;
      wait = std::chrono::milliseconds(0);
      const std::uint64_t number = sequence++;
      plugin::DeviceSample& sample = samples[count];
      if (!decode(std::span<const std::uint8_t>(report.data(), received->size), sample)) continue;
      sample.sequence = number;
      sample.timestamp = received->timestamp;
      ++count;
    }
    return count;
  }
  // The hand a simulated glove is for, from its channel names.
  static Side sideOf(const plugin::DeviceDescription& device);
  // " (replayed from FILE)", the end of a replayed device's name.
  static std::string replayedFrom(const nlohmann::ordered_json& settings);
  // Writes the session recorded since open, when the settings asked for it ("record": path).
  Status saveRecording();

 private:
  Result<plugin::DeviceDescription> doOpen(std::string_view deviceId,
                                           const nlohmann::ordered_json& options) noexcept final;
  std::vector<plugin::DeviceDescription> doEnumerate() noexcept final;
  std::vector<plugin::HotplugEvent> doPollHotplug() noexcept final;
  // The plugin configuration with an open call's options over it, each option a configuration
  // key declares a rule for checked by it (the error names the option and what it takes). The
  // configuration's keys are then present and valid: drivers read them without fallbacks.
  Result<nlohmann::ordered_json> settings(const nlohmann::ordered_json& options) const;
  // A transport replaying a recorded session when the settings ask for one ("trace": path,
  // "replay": "realtime" or "fast"); nullptr when they do not.
  Result<std::unique_ptr<Transport>> replayTransport(const nlohmann::ordered_json& settings) const;
  // Wraps `transport` so that the session is recorded when the settings ask for it ("record").
  std::unique_ptr<Transport> recordIfAsked(std::unique_ptr<Transport> transport,
                                           const nlohmann::ordered_json& settings,
                                           const std::string& device);

  std::vector<plugin::CalibrationPose> doCalibrationPoses() const noexcept override;
  Result<nlohmann::ordered_json> doCalibrate(
      std::span<const plugin::CalibrationRecording> recordings) noexcept override;
  Status doApplyCalibration(const nlohmann::ordered_json& calibration) noexcept override;
  Status doToPosture(const plugin::DeviceSample& sample, Posture& posture) const noexcept override;

  std::string driverId_;
  nlohmann::ordered_json configuration_;
  plugin::SettingRules rules_;
  TransportKind kind_;
  SimulatedDeviceRegistry simulated_;
  std::string simulatedId_;  // the simulated glove that is open, if one is
  double replugAfter_ = 1.0;
  HotplugEventQueue present_;  // connectedChanges: the devices connected at the last call
  std::map<std::string, plugin::DeviceDescription, std::less<>> known_;
  std::string recordPath_;
  RecordingTransport* recorder_ = nullptr;  // inside the open transport, when recording
  std::vector<std::string> channels_;
  ChannelCalibrator calibrator_;
  GloveMapping mapping_;
};

// The factory of a glove driver plugin:
//   SIGNWRIGHT_PLUGIN_INPUT_DEVICE(signwright::devices::createGloveDriver<MyGloveDriver>)
template <typename Driver>
std::unique_ptr<Driver> createGloveDriver(const plugin::PluginContext& context) {
  return std::make_unique<Driver>(context);
}

// A glove on a serial port: every USB serial port is offered (a port could hold any serial glove),
// the real device is the port at the "baud" setting, and a simulated glove is a device model on a
// pseudo-terminal (PtyBridge) opened the same way.
class SerialGloveDriver : public GloveDriver {
 public:
  explicit SerialGloveDriver(const plugin::PluginContext& context)
      : GloveDriver(context, TransportKind::Serial) {}

 protected:
  // What the driver calls a glove on `port`.
  virtual plugin::DeviceDescription portDescription(const SerialPortInfo& port) const = 0;
  // The model of the simulated glove `device`.
  virtual std::unique_ptr<DeviceModel> simulatedModel(const plugin::DeviceDescription& device,
                                                      SimulationOptions simulation) = 0;
  // Reads what `transport` has, waiting at most `timeout`, and hands the bytes with the time they
  // came to `take(bytes, timestamp)`; the message of a failed read goes to `error`.
  template <typename Take>
  static void receive(Transport& transport, std::span<std::uint8_t> buffer,
                      std::chrono::milliseconds timeout, std::optional<std::string>& error,
                      Take&& take) {
    auto received = transport.read(buffer, timeout);
    if (!received.ok()) {
      error = received.error().message;
    } else if (received->size > 0) {
      take(std::span<const std::uint8_t>(buffer.data(), received->size), received->timestamp);
    }
  }
  // The pseudo-terminal of the simulated glove that is open ("" when none is).
  std::string bridgePath() const { return bridge_ ? bridge_->devicePath() : std::string(); }
  // Stops the simulated glove, if one runs (close).
  void stopBridge() { bridge_.reset(); }

  std::vector<plugin::DeviceDescription> connectedDevices() override;
  std::vector<plugin::HotplugEvent> connectedChanges() override;
  Result<std::unique_ptr<Transport>> openSimulated(const plugin::DeviceDescription& device,
                                                   SimulationOptions simulation,
                                                   const nlohmann::ordered_json& settings) override;
  Result<std::unique_ptr<Transport>> openConnected(const std::string& id,
                                                   const nlohmann::ordered_json& settings) override;

 private:
  std::unique_ptr<PtyBridge> bridge_;
  HotplugEventQueue ports_;
};

}  // namespace signwright::devices
