// The OpenGloves / LucidGloves driver: alpha-encoded lines over a serial port
// (codecs/opengloves.hpp).
//
// Device ids: a serial port path ("/dev/ttyACM0", a /dev/serial/by-id link), or "sim:opengloves" /
// "sim:opengloves-left" for a simulated glove on a pseudo-terminal. Open options (over the plugin
// configuration): baud, maxAnalog, lockStep, hand, infoWait, forceFeedback ([thumb, index, middle,
// ring, pinky] in [0, 1], sent with the first lock-step answer), trace/replay/record, simulation.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "signwright/devices/codecs/opengloves.hpp"
#include "signwright/devices/glove_driver.hpp"
#include "signwright/devices/hotplug.hpp"
#include "signwright/devices/line_framer.hpp"
#include "signwright/devices/pty_bridge.hpp"
#include "signwright/devices/serial_transport.hpp"
#include "signwright/devices/simulators/simulated_gloves.hpp"
#include "signwright/kernel/plugin/export.hpp"

namespace signwright::devices {
namespace {

using nlohmann::ordered_json;
using namespace plugin;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr std::size_t kReadBuffer = 4096;

DeviceDescription simulatedDescription(const std::string& id, Side side) {
  return {
      id,
      std::string("Simulated OpenGloves glove (") + (side == Side::Left ? "left" : "right") + ")",
      "simulated", openGlovesChannels(side), 100.0};
}

class OpenGlovesDriver final : public SerialGloveDriver {
 public:
  explicit OpenGlovesDriver(const PluginContext& context) : SerialGloveDriver(context) {
    addSimulated(simulatedDescription("sim:opengloves", Side::Right));
    addSimulated(simulatedDescription("sim:opengloves-left", Side::Left));
  }

 private:
  static Side handOf(const ordered_json& s) {
    return s.at("hand").get<std::string>() == "left" ? Side::Left : Side::Right;
  }

  DeviceDescription portDescription(const SerialPortInfo& port) const override {
    std::string name = "OpenGloves glove on " + port.path;
    if (!port.product.empty()) name += " (" + port.product + ")";
    return {port.path, name, "serial", openGlovesChannels(handOf(configuration())), 0.0};
  }

  std::unique_ptr<DeviceModel> simulatedModel(const DeviceDescription& device,
                                              SimulationOptions simulation) override {
    simulation.side = sideOf(device);
    return std::make_unique<OpenGlovesModel>(std::move(simulation));
  }

  Result<DeviceDescription> openDevice(const std::string& id, const ordered_json& s) override {
    const double infoWait = s.at("infoWait").get<double>();
    maxAnalog_ = s.at("maxAnalog").get<std::uint16_t>();
    lockStep_ = s.at("lockStep").get<bool>();
    force_.reset();
    if (s.contains("forceFeedback") && !s.at("forceFeedback").is_null()) {
      const ordered_json& force = s.at("forceFeedback");
      if (!force.is_array() || force.size() != kOpenGlovesFingers ||
          !std::all_of(force.begin(), force.end(),
                       [](const ordered_json& v) { return v.is_number(); })) {
        return Error{"forceFeedback: five numbers in [0, 1] (thumb, index, middle, ring, pinky)"};
      }
      std::array<float, kOpenGlovesFingers> values{};
      for (std::size_t f = 0; f < kOpenGlovesFingers; ++f)
        values[f] = std::clamp(force[f].get<float>(), 0.0f, 1.0f);
      force_ = values;
    }

    auto opened = openTransport(id, s);
    if (!opened.ok()) return opened.error();
    Side side = handOf(s);
    std::string name = "OpenGloves glove on " + id;
    std::string kind = "serial";
    if (opened->source == TransportSource::Replay) {
      name = "OpenGloves glove" + replayedFrom(s);
    } else if (opened->source == TransportSource::Simulated) {
      side = sideOf(*opened->simulated);
      name = opened->simulated->name + " on " + bridgePath();
      kind = "simulated";
    }
    transport_ = std::move(opened->transport);
    framer_.reset(false);
    queue_.clear();
    values_.fill(kNaN);
    sequence_ = 0;
    answered_ = false;
    pendingError_.reset();

    // Firmware with force feedback may be waiting for the answer to a packet it sent before we
    // opened the port (and that the open discarded): a bare line releases it at once instead of
    // after its one-second timeout. LucidGloves ignores lines shorter than five characters.
    if (lockStep_ && !s.contains("trace")) answer();

    // Listen briefly for the info packet (firmware version, device type, hand); packets that arrive
    // meanwhile are answered and kept. Firmware without info packets (LucidGloves) costs infoWait.
    info_ = {};
    const std::int64_t until = steadyNow() + static_cast<std::int64_t>(infoWait * 1e6);
    while (!info_.hand && steadyNow() < until && !pendingError_)
      pump(std::chrono::milliseconds(10));
    if (pendingError_) {
      const std::string why = *pendingError_;
      transport_.reset();
      stopBridge();
      return Error{why};
    }
    if (info_.hand) side = *info_.hand == 0 ? Side::Left : Side::Right;
    if (info_.firmwareVersion) {
      name +=
          " (" +
          std::string(info_.deviceType && *info_.deviceType == 0 ? "LucidGloves" : "OpenGloves") +
          " firmware " + std::to_string(*info_.firmwareVersion) + ", " +
          (side == Side::Left ? "left" : "right") + ")";
    }
    DeviceDescription description{id, name, kind, openGlovesChannels(side), 0.0};
    prepareChannels(description.channels);
    return description;
  }

  // Reads what the transport has (waiting at most `timeout`), decodes the lines and answers them.
  void pump(std::chrono::milliseconds timeout) {
    receive(*transport_, buffer_, timeout, pendingError_,
            [&](std::span<const std::uint8_t> bytes, std::int64_t timestamp) {
              framer_.feed(
                  bytes, [&](std::string_view line) { onLine(line, timestamp); },
                  [&](std::string_view line) { onFirstLine(line); });
            });
  }

  // The line before the stream is known to be in step may have lost its start. An info packet that
  // begins with a key is still whole from there on (each key carries its own value), so the
  // firmware version, device type and hand it names are kept; anything else is dropped.
  void onFirstLine(std::string_view line) {
    answer();  // in lock-step the firmware waits for an answer to whatever it sent
    if (line.rfind("(Z", 0) != 0) return;
    OpenGlovesInput input;
    OpenGlovesInfo info;
    if (decodeOpenGloves(line, maxAnalog_, input, info).kind != OpenGlovesPacketKind::Info) return;
    if (info.firmwareVersion) info_.firmwareVersion = info.firmwareVersion;
    if (info.deviceType) info_.deviceType = info.deviceType;
    if (info.hand) info_.hand = info.hand;
  }

  void onLine(std::string_view line, std::int64_t timestamp) {
    OpenGlovesInput input;
    OpenGlovesInfo info;
    const OpenGlovesDecoded decoded = decodeOpenGloves(line, maxAnalog_, input, info);
    answer();
    switch (decoded.kind) {
      case OpenGlovesPacketKind::Empty:
        return;
      case OpenGlovesPacketKind::Info:
        if (info.firmwareVersion) info_.firmwareVersion = info.firmwareVersion;
        if (info.deviceType) info_.deviceType = info.deviceType;
        if (info.hand) info_.hand = info.hand;
        return;
      case OpenGlovesPacketKind::Malformed:
        ++sequence_;  // a packet the glove sent and we could not read: a gap downstream
        return;
      case OpenGlovesPacketKind::Input:
        break;
    }
    const float scale = 1.0f / static_cast<float>(maxAnalog_);
    for (std::size_t f = 0; f < kOpenGlovesFingers; ++f) {
      if ((input.curlPresent >> f) & 1u) values_[f] = static_cast<float>(input.curl[f]) * scale;
      if ((input.splayPresent >> f) & 1u)
        values_[kOpenGlovesSplayChannel + f] = static_cast<float>(input.splay[f]) * scale;
      for (std::size_t j = 0; j < kOpenGlovesJoints; ++j) {
        if ((input.jointPresent >> (f * kOpenGlovesJoints + j)) & 1u) {
          values_[kOpenGlovesJointChannel + f * kOpenGlovesJoints + j] =
              static_cast<float>(input.joint[f][j]) * scale;
        }
      }
      // Per-joint firmware sends joint 0 as the finger's letter: once any joint key of a finger has
      // been seen, the letter is that finger's joint 0.
      const std::uint32_t fingerJoints = (input.jointPresent >> (f * kOpenGlovesJoints)) & 0xFu;
      if (fingerJoints != 0 && ((input.curlPresent >> f) & 1u) && (fingerJoints & 1u) == 0) {
        values_[kOpenGlovesJointChannel + f * kOpenGlovesJoints] =
            static_cast<float>(input.curl[f]) * scale;
      }
    }
    if (input.joystickXPresent)
      values_[kOpenGlovesJoystickChannel] = static_cast<float>(input.joystickX) * scale;
    if (input.joystickYPresent)
      values_[kOpenGlovesJoystickChannel + 1] = static_cast<float>(input.joystickY) * scale;
    if (input.triggerPresent)
      values_[kOpenGlovesTriggerChannel] = static_cast<float>(input.trigger) * scale;
    for (std::size_t b = 0; b < kOpenGlovesButtonCount; ++b) {
      values_[kOpenGlovesButtonChannel + b] = ((input.buttons >> b) & 1u) != 0 ? 1.0f : 0.0f;
    }
    DeviceSample sample;
    sample.sequence = sequence_++;
    sample.timestamp = timestamp;
    sample.channelCount = static_cast<std::uint16_t>(kOpenGlovesChannelCount);
    std::copy(values_.begin(), values_.end(), sample.values.begin());
    queue_.push(sample);
  }

  // The newline lock-step: every line the glove sends gets one line back.
  void answer() {
    if (!lockStep_) return;
    std::array<char, 64> line{};
    std::size_t size = 1;
    line[0] = '\n';
    if (force_ && !answered_) size = encodeForceFeedback(*force_, line);
    answered_ = true;
    if (Status written =
            transport_->write({reinterpret_cast<const std::uint8_t*>(line.data()), size});
        !written) {
      pendingError_ = written.error().message;
    }
  }

  Result<std::size_t> doRead(std::span<DeviceSample> samples,
                             std::uint32_t timeoutMilliseconds) noexcept override {
    std::size_t count = 0;
    const std::int64_t deadline =
        steadyNow() + static_cast<std::int64_t>(timeoutMilliseconds) * 1'000'000;
    while (count < samples.size()) {
      if (queue_.pop(samples[count])) {
        ++count;
        continue;
      }
      if (pendingError_) break;
      const std::int64_t left = deadline - steadyNow();
      if (count > 0 || left <= 0) {
        // Take what is there without waiting.
        pump(std::chrono::milliseconds(0));
        if (queue_.empty()) break;
        continue;
      }
      pump(std::chrono::milliseconds(std::max<std::int64_t>(1, left / 1'000'000)));
    }
    if (count == 0 && pendingError_) {
      deviceLost();
      return Error{*pendingError_};
    }
    return count;
  }

  Status doClose() noexcept override {
    Status saved = saveRecording();
    transport_.reset();
    stopBridge();
    return saved;
  }

  std::unique_ptr<Transport> transport_;
  LineFramer framer_{512};
  SampleQueue queue_;
  std::array<std::uint8_t, kReadBuffer> buffer_{};
  std::array<float, kOpenGlovesChannelCount> values_{};
  std::uint64_t sequence_ = 0;
  std::uint16_t maxAnalog_ = kOpenGlovesDefaultMaxAnalog;
  bool lockStep_ = true;
  bool answered_ = false;
  std::optional<std::array<float, kOpenGlovesFingers>> force_;
  OpenGlovesInfo info_;
  std::optional<std::string> pendingError_;
};

}  // namespace
}  // namespace signwright::devices

SIGNWRIGHT_PLUGIN_INPUT_DEVICE(
    signwright::devices::createGloveDriver<signwright::devices::OpenGlovesDriver>)
