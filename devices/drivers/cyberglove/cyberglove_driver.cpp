// The CyberGlove II/III driver: binary records over serial (codecs/cyberglove.hpp), streamed ('S')
// or polled ('G').
//
// Device ids: a serial port path, or sim:cyberglove (22 sensors) / sim:cyberglove-18 for a
// simulated glove on a pseudo-terminal. Open options: baud, mode ("stream" or "poll"), rate (poll
// rate, Hz), hand, sensors (18, 22, or 0 to ask the glove), trace/replay/record, simulation.
#include <algorithm>
#include <memory>
#include <string>

#include "signwright/devices/codecs/cyberglove.hpp"
#include "signwright/devices/glove_driver.hpp"
#include "signwright/devices/hotplug.hpp"
#include "signwright/devices/pty_bridge.hpp"
#include "signwright/devices/serial_transport.hpp"
#include "signwright/devices/simulators/simulated_gloves.hpp"
#include "signwright/kernel/plugin/export.hpp"

namespace {

using nlohmann::ordered_json;
using signwright::Error;
using signwright::Result;
using signwright::Side;
using signwright::Status;
using namespace signwright::devices;
using namespace signwright::plugin;

constexpr std::int64_t kMillisecond = 1'000'000;
constexpr std::int64_t kPollRetry =
    200 * kMillisecond;  // a poll unanswered this long is sent again
constexpr std::int64_t kQueryWait = 500 * kMillisecond;

std::string gloveName(std::uint8_t sensors, Side side) {
  return "CyberGlove (" + std::to_string(sensors) + " sensors, " +
         (side == Side::Left ? "left" : "right") + ")";
}

class CyberGloveDriver final : public GloveDriver {
 public:
  explicit CyberGloveDriver(const PluginContext& context) : GloveDriver(context) {
    simulated_.add({"sim:cyberglove", gloveName(22, Side::Right) + " (simulated)", "simulated",
                    cyberGloveChannels(22, Side::Right), 100.0});
    simulated_.add({"sim:cyberglove-18", gloveName(18, Side::Right) + " (simulated)", "simulated",
                    cyberGloveChannels(18, Side::Right), 100.0});
  }

 private:
  static Side handOf(const ordered_json& s) {
    return s.at("hand").get<std::string>() == "left" ? Side::Left : Side::Right;
  }

  std::vector<DeviceDescription> doEnumerate() noexcept override {
    return valueOr(guarded("enumerate",
                           [&]() -> Result<std::vector<DeviceDescription>> {
                             auto devices = simulated_.present(steadyNow());
                             for (const SerialPortInfo& port : listSerialPorts())
                               devices.push_back(portDescription(port, configuration()));
                             return devices;
                           }),
                   std::vector<DeviceDescription>{});
  }

  static DeviceDescription portDescription(const SerialPortInfo& port, const ordered_json& s) {
    const auto sensors = static_cast<std::uint8_t>(s.at("sensors").get<int>() == 18 ? 18 : 22);
    std::string name = "CyberGlove on " + port.path;
    if (!port.product.empty()) name += " (" + port.product + ")";
    return {port.path, name, "serial", cyberGloveChannels(sensors, handOf(s)), 0.0};
  }

  Result<DeviceDescription> doOpen(std::string_view deviceId,
                                   const ordered_json& options) noexcept override {
    return guarded("open", [&]() -> Result<DeviceDescription> {
      return openDevice(std::string(deviceId), options);
    });
  }

  Result<DeviceDescription> openDevice(const std::string& id, const ordered_json& options) {
    auto checked = settings(options);
    if (!checked.ok()) return checked.error();
    const ordered_json s = std::move(checked).value();
    const auto baud = s.at("baud").get<std::uint32_t>();
    const int sensors = s.at("sensors").get<int>();
    if (sensors != 0 && sensors != 18 && sensors != 22)
      return Error{"sensors: 18, 22, or 0 to ask the glove"};
    Side side = handOf(s);
    const double rate = s.at("rate").get<double>();
    poll_ = s.at("mode").get<std::string>() == "poll";
    pollPeriod_ = static_cast<std::int64_t>(1e9 / rate);

    simulatedId_.clear();
    auto replay = replayTransport(s, signwright::devices::TransportKind::Serial);
    if (!replay.ok()) return replay.error();
    std::unique_ptr<Transport> transport = std::move(replay).value();
    std::string name;
    std::string kind = "serial";
    bool replaying = false;
    if (transport) {
      replaying = true;
      name = "CyberGlove (replayed from " + s["trace"].get<std::string>() + ")";
    } else if (const DeviceDescription* sim = simulated_.find(id)) {
      if (Status available = simulated_.available(id, steadyNow()); !available)
        return available.error();
      auto simulation = simulationOptions(s);
      if (!simulation.ok()) return simulation.error();
      if (simulated_.unplugConsumed(id)) simulation->unplugAfter.reset();
      replugAfter_ = simulation->replugAfter;
      const auto count = static_cast<std::uint8_t>(sim->channels.size());
      const std::uint32_t deviceBaud = simulation->baud;
      auto bridge = PtyBridge::start(
          std::make_unique<CyberGloveModel>(count, side, std::move(simulation).value()),
          {.deviceBaud = deviceBaud, .paceToBaud = true});
      if (!bridge.ok()) return bridge.error();
      bridge_ = std::move(bridge).value();
      auto serial = SerialTransport::open({.path = bridge_->devicePath(), .baud = baud});
      if (!serial.ok()) return serial.error();
      transport = std::move(serial).value();
      simulatedId_ = id;
      name = "Simulated " + gloveName(count, side) + " on " + bridge_->devicePath();
      kind = "simulated";
    } else {
      auto serial = SerialTransport::open({.path = id, .baud = baud});
      if (!serial.ok()) return serial.error();
      transport = std::move(serial).value();
      name = "CyberGlove on " + id;
    }
    transport_ = recordIfAsked(std::move(transport), s, "cyberglove " + id);
    queue_.clear();
    sequence_ = 0;
    pendingError_.reset();
    framer_.reset();
    std::uint8_t count = static_cast<std::uint8_t>(sensors);
    if (!replaying) {
      // Stop a stream a previous program may have left running, then ask the glove what it is.
      if (Status stopped = send({kCyberGloveStopStream}); !stopped) return stopped.error();
      if (count == 0) {
        framer_.configure(22, false);
        if (Status asked = send({'?', 'S'}); !asked) return asked.error();
        const std::int64_t until = steadyNow() + kQueryWait;
        while (answeredSensors_ == 0 && !pendingError_ && steadyNow() < until)
          pump(std::chrono::milliseconds(20));
        if (pendingError_) return Error{*pendingError_};
        if (answeredSensors_ != 18 && answeredSensors_ != 22) {
          transport_.reset();
          bridge_.reset();
          return Error{"no CyberGlove answered \"?S\" on " + id + " within 500 ms (is it on, at " +
                       std::to_string(baud) + " baud?)"};
        }
        count = answeredSensors_;
      }
    } else if (count == 0) {
      count = 22;
    }
    framer_.configure(count, false);
    queue_.clear();
    sequence_ = 0;
    if (!replaying) {
      if (poll_) {
        nextPoll_ = steadyNow();
        pollOutstanding_ = false;
      } else if (Status started = send({kCyberGloveStream}); !started) {
        return started.error();
      }
    }
    DeviceDescription description{id, name, kind, cyberGloveChannels(count, side),
                                  poll_ ? rate : 0.0};
    if (!simulatedId_.empty()) description.sampleRate = poll_ ? rate : 100.0;
    prepareChannels(description.channels);
    return description;
  }

  Status send(std::initializer_list<std::uint8_t> bytes) {
    const std::vector<std::uint8_t> data(bytes);
    return transport_->write(data);
  }

  void pump(std::chrono::milliseconds timeout) {
    auto received = transport_->read(buffer_, timeout);
    if (!received.ok()) {
      pendingError_ = received.error().message;
      return;
    }
    if (received->size == 0) return;
    const std::int64_t timestamp = received->timestamp;
    const std::size_t brokenBefore = framer_.truncated() + framer_.overlong();
    framer_.feed({buffer_.data(), received->size},
                 [&](const CyberGloveRecord& record) { onRecord(record, timestamp); });
    // Records that arrived broken were records the glove sent: gaps downstream.
    sequence_ += framer_.truncated() + framer_.overlong() - brokenBefore;
  }

  void onRecord(const CyberGloveRecord& record, std::int64_t timestamp) {
    switch (record.kind) {
      case CyberGloveRecordKind::Query:
        if (record.code == 'S' && record.payloadSize >= 1) answeredSensors_ = record.payload[0];
        return;
      case CyberGloveRecordKind::Error:
        ++sequence_;  // "es": sampling too fast, "eg": glove unplugged from its box: no record this
                      // time
        pollOutstanding_ = false;
        return;
      case CyberGloveRecordKind::Poll:
        pollOutstanding_ = false;
        break;
      case CyberGloveRecordKind::Stream:
        break;
    }
    DeviceSample sample;
    sample.sequence = sequence_++;
    sample.timestamp = timestamp;
    sample.channelCount = record.count;
    // Sensor bytes run 1..255: as a fraction of that range.
    for (std::size_t s = 0; s < record.count; ++s)
      sample.values[s] = (static_cast<float>(record.values[s]) - 1.0f) / 254.0f;
    queue_.push(sample);
  }

  void pollIfDue() {
    if (!poll_) return;
    const std::int64_t now = steadyNow();
    if (pollOutstanding_ && now - lastPoll_ < kPollRetry) return;
    if (now < nextPoll_) return;
    if (Status sent = send({kCyberGlovePoll}); !sent) {
      pendingError_ = sent.error().message;
      return;
    }
    pollOutstanding_ = true;
    lastPoll_ = now;
    nextPoll_ = std::max(nextPoll_ + pollPeriod_, now);
  }

  Result<std::size_t> doRead(std::span<DeviceSample> samples,
                             std::uint32_t timeoutMilliseconds) noexcept override {
    std::size_t count = 0;
    const std::int64_t deadline =
        steadyNow() + static_cast<std::int64_t>(timeoutMilliseconds) * kMillisecond;
    while (count < samples.size()) {
      if (queue_.pop(samples[count])) {
        ++count;
        continue;
      }
      if (pendingError_) break;
      pollIfDue();
      const std::int64_t now = steadyNow();
      const std::int64_t left = deadline - now;
      if (count > 0 || left <= 0) {
        pump(std::chrono::milliseconds(0));
        if (queue_.empty()) break;
        continue;
      }
      // Wake for the next poll in poll mode.
      std::int64_t wait = left;
      if (poll_ && !pollOutstanding_)
        wait = std::min(wait, std::max<std::int64_t>(nextPoll_ - now, 0));
      pump(std::chrono::milliseconds(std::max<std::int64_t>(1, wait / kMillisecond)));
    }
    if (count == 0 && pendingError_) {
      if (!simulatedId_.empty()) simulated_.unplugged(simulatedId_, steadyNow(), replugAfter_);
      return Error{*pendingError_};
    }
    return count;
  }

  Status doClose() noexcept override {
    if (transport_ && !pendingError_ && !poll_) (void)send({kCyberGloveStopStream});
    Status saved = saveRecording();
    transport_.reset();
    bridge_.reset();
    answeredSensors_ = 0;
    return saved;
  }

  std::vector<HotplugEvent> doPollHotplug() noexcept override {
    return valueOr(
        guarded("pollHotplug",
                [&]() -> Result<std::vector<HotplugEvent>> {
                  auto events = simulated_.poll(steadyNow());
                  for (const SerialPortEvent& event : pollSerialPorts(ports_)) {
                    events.push_back({event.kind, portDescription(event.port, configuration())});
                  }
                  return events;
                }),
        std::vector<HotplugEvent>{});
  }

  std::unique_ptr<PtyBridge> bridge_;
  std::unique_ptr<Transport> transport_;
  SimulatedDeviceRegistry simulated_;
  HotplugEventQueue ports_;
  std::string simulatedId_;
  double replugAfter_ = 1.0;
  CyberGloveFramer framer_;
  SampleQueue queue_;
  std::array<std::uint8_t, 1024> buffer_{};
  std::uint64_t sequence_ = 0;
  std::uint8_t answeredSensors_ = 0;
  bool poll_ = false;
  bool pollOutstanding_ = false;
  std::int64_t pollPeriod_ = 10 * kMillisecond;
  std::int64_t nextPoll_ = 0;
  std::int64_t lastPoll_ = 0;
  std::optional<std::string> pendingError_;
};

std::unique_ptr<CyberGloveDriver> createCyberGloveDriver(const PluginContext& context) {
  return std::make_unique<CyberGloveDriver>(context);
}

}  // namespace

SIGNWRIGHT_PLUGIN_INPUT_DEVICE(createCyberGloveDriver)
