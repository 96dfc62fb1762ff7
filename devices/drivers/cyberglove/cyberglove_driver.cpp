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

namespace signwright::devices {
namespace {

using nlohmann::ordered_json;
using namespace plugin;

constexpr std::int64_t kMillisecond = 1'000'000;
constexpr std::int64_t kPollRetry =
    200 * kMillisecond;  // a poll unanswered this long is sent again
constexpr std::int64_t kQueryWait = 500 * kMillisecond;

std::string gloveName(std::uint8_t sensors, Side side) {
  return "CyberGlove (" + std::to_string(sensors) + " sensors, " +
         (side == Side::Left ? "left" : "right") + ")";
}

class CyberGloveDriver final : public SerialGloveDriver {
 public:
  explicit CyberGloveDriver(const PluginContext& context) : SerialGloveDriver(context) {
    addSimulated({"sim:cyberglove", gloveName(22, Side::Right) + " (simulated)", "simulated",
                  cyberGloveChannels(22, Side::Right), 100.0});
    addSimulated({"sim:cyberglove-18", gloveName(18, Side::Right) + " (simulated)", "simulated",
                  cyberGloveChannels(18, Side::Right), 100.0});
  }

 private:
  static Side handOf(const ordered_json& s) {
    return s.at("hand").get<std::string>() == "left" ? Side::Left : Side::Right;
  }

  DeviceDescription portDescription(const SerialPortInfo& port) const override {
    const ordered_json& s = configuration();
    const auto sensors = static_cast<std::uint8_t>(s.at("sensors").get<int>() == 18 ? 18 : 22);
    std::string name = "CyberGlove on " + port.path;
    if (!port.product.empty()) name += " (" + port.product + ")";
    return {port.path, name, "serial", cyberGloveChannels(sensors, handOf(s)), 0.0};
  }

  // The simulated glove has the sensors its id says, on the hand the settings give.
  std::unique_ptr<DeviceModel> simulatedModel(const DeviceDescription& device,
                                              SimulationOptions simulation) override {
    return std::make_unique<CyberGloveModel>(static_cast<std::uint8_t>(device.channels.size()),
                                             side_, std::move(simulation));
  }

  Result<DeviceDescription> openDevice(const std::string& id, const ordered_json& s) override {
    const auto baud = s.at("baud").get<std::uint32_t>();
    const int sensors = s.at("sensors").get<int>();
    if (sensors != 0 && sensors != 18 && sensors != 22)
      return Error{"sensors: 18, 22, or 0 to ask the glove"};
    side_ = handOf(s);
    const double rate = s.at("rate").get<double>();
    poll_ = s.at("mode").get<std::string>() == "poll";
    pollPeriod_ = static_cast<std::int64_t>(1e9 / rate);

    auto opened = openTransport(id, s);
    if (!opened.ok()) return opened.error();
    const bool replaying = opened->source == TransportSource::Replay;
    std::string name = "CyberGlove on " + id;
    std::string kind = "serial";
    if (replaying) {
      name = "CyberGlove" + replayedFrom(s);
    } else if (opened->source == TransportSource::Simulated) {
      name = "Simulated " +
             gloveName(static_cast<std::uint8_t>(opened->simulated->channels.size()), side_) +
             " on " + bridgePath();
      kind = "simulated";
    }
    transport_ = std::move(opened->transport);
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
          stopBridge();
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
    DeviceDescription description{id, name, kind, cyberGloveChannels(count, side_),
                                  poll_ ? rate : 0.0};
    if (opened->source == TransportSource::Simulated) description.sampleRate = poll_ ? rate : 100.0;
    prepareChannels(description.channels);
    return description;
  }

  Status send(std::initializer_list<std::uint8_t> bytes) {
    const std::vector<std::uint8_t> data(bytes);
    return transport_->write(data);
  }

  void pump(std::chrono::milliseconds timeout) {
    receive(*transport_, buffer_, timeout, pendingError_,
            [&](std::span<const std::uint8_t> bytes, std::int64_t timestamp) {
              const std::size_t brokenBefore = framer_.truncated() + framer_.overlong();
              framer_.feed(bytes,
                           [&](const CyberGloveRecord& record) { onRecord(record, timestamp); });
              // Records that arrived broken were records the glove sent: gaps downstream.
              sequence_ += framer_.truncated() + framer_.overlong() - brokenBefore;
            });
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
      deviceLost();
      return Error{*pendingError_};
    }
    return count;
  }

  Status doClose() noexcept override {
    if (transport_ && !pendingError_ && !poll_) (void)send({kCyberGloveStopStream});
    Status saved = saveRecording();
    transport_.reset();
    stopBridge();
    answeredSensors_ = 0;
    return saved;
  }

  std::unique_ptr<Transport> transport_;
  Side side_ = Side::Right;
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

}  // namespace
}  // namespace signwright::devices

SIGNWRIGHT_PLUGIN_INPUT_DEVICE(
    signwright::devices::createGloveDriver<signwright::devices::CyberGloveDriver>)
