#pragma once
// Device models of the gloves Signwright drives (simulated_transport.hpp), speaking their real
// protocols byte for byte:
//   OpenGlovesModel   OpenGloves/LucidGloves firmware: alpha-encoded lines, the info packet (at
//                     start, and again when the host is first heard from), the
//                     newline lock-step (waits for the host's answer, gives up after the Arduino
//                     serial timeout), force-feedback commands, a configurable ADC maximum
//   FiveDtModel       a 5DT Data Glove Ultra: 64-byte HID reports, 5 or 14 sensors
//   CyberGloveModel   a CyberGlove II/III: 'G' polls, 'S' streaming, ^C, "?S", 18 or 22 sensors
//   HidGloveModel     any glove described by a report map (codecs/hid_report_map.hpp)
// Serial models run on a PtyBridge (a pseudo-terminal); report models on a SimulatedTransport.
// Each follows a HandMotion through SimulatedSensors, and can misbehave on purpose: garbage between
// packets, packets split across writes, empty (all-zero) and short reports, unplugging.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/devices/codecs/cyberglove.hpp"
#include "signwright/devices/codecs/fivedt.hpp"
#include "signwright/devices/codecs/hid_report_map.hpp"
#include "signwright/devices/codecs/opengloves.hpp"
#include "signwright/devices/line_framer.hpp"
#include "signwright/devices/simulated_transport.hpp"
#include "signwright/devices/simulators/hand_motion.hpp"

namespace signwright::devices {

// What a simulated glove does, from a driver's "simulation" open option (docs/devices.md):
//   {"motion": "demo", "hold": 3, "seed": 0, "noise": 0, "rate": 100, "unplugAfter": 2.5,
//    "replugAfter": 1, "garbageEvery": 0, "splitPackets": false, "emptyEvery": 0, "shortEvery": 0,
//    "maxAnalog": 4095, "lockStep": true, "baud": 115200, "info": true, "splay": true,
//    "joints": false, "side": "right", "sensors": 14}
struct SimulationOptions {
  HandMotion motion;                  // default: "demo"
  SensorImperfection sensors;         // seed, noise
  double rate = 0.0;                  // packets per second; 0: the device's usual rate
  std::optional<double> unplugAfter;  // seconds after the start: the cable is pulled
  double replugAfter = 1.0;           // seconds after an unplug: the device is back
  std::size_t garbageEvery = 0;       // a garbage packet before every n-th packet (0: never)
  bool splitPackets = false;          // each packet in two writes, 0.2 ms apart
  std::size_t emptyEvery = 0;         // HID: an all-zero report instead of every n-th
  std::size_t shortEvery = 0;         // HID: a truncated report instead of every n-th
  // OpenGloves
  std::uint16_t maxAnalog = kOpenGlovesDefaultMaxAnalog;
  bool lockStep = true;  // firmware with force feedback: waits for the host's line
  std::uint32_t baud = 115200;
  bool info = true;     // sends the (ZV)(ZG)(ZH) info packet first
  bool splay = true;    // sends (AB)..(EB)
  bool joints = false;  // sends per-joint curls (xAy)
  // Gloves that come in variants
  std::optional<Side> side;
  std::optional<std::uint8_t> sensorCount;
};
Result<SimulationOptions> parseSimulationOptions(const nlohmann::ordered_json& options);

// What the simulated gloves share: their simulation options, their sensors, the clock of their
// motion (started by the first next()), the pulled cable ("unplugAfter") and the schedule of their
// packets.
class SimulatedGlove : public DeviceModel {
 protected:
  SimulatedGlove(std::span<const std::string> channels, SimulationOptions&& options)
      : options_(std::move(options)), sensors_(channels, options_.sensors) {}
  // Called first by next(): starts the clock; true once the cable is pulled (next() then answers
  // the disconnection).
  bool unplugged(std::int64_t now);
  // The packet due now: answers its time and schedules the next one at `rate` packets per second
  // (never in the past: a reader that stalled gets no burst of old packets).
  std::int64_t takeDue(std::int64_t now, double packetsPerSecond);
  // The option's rate, else the glove's `usual` one.
  double rate(double usual) const { return options_.rate > 0.0 ? options_.rate : usual; }
  // The sensor readings of the motion at model time `at`.
  void read(std::int64_t at, std::span<float> readings);

  SimulationOptions options_;
  SimulatedSensors sensors_;
  std::int64_t start_ = -1;
  std::int64_t nextDue_ = 0;
};

class OpenGlovesModel final : public SimulatedGlove {
 public:
  explicit OpenGlovesModel(SimulationOptions options);
  Emission next(std::int64_t now, std::span<std::uint8_t> out) override;
  void hostWrote(std::span<const std::uint8_t> bytes, std::int64_t now) override;

  std::size_t packetsSent() const { return packets_; }
  std::size_t answers() const { return answers_; }  // lock-step lines received
  std::size_t stalls() const { return stalls_; }    // waits that timed out
  std::size_t forceFeedbackCommands() const { return forceCommands_; }
  const std::array<float, kOpenGlovesFingers>& forceFeedback() const { return force_; }
  const std::vector<std::string>& commands() const { return commands_; }  // Z commands

 private:
  std::size_t emitPacket(std::int64_t now, std::span<std::uint8_t> out);
  LineFramer fromHost_{256};
  std::int64_t waitingSince_ = -1;
  std::vector<std::uint8_t> pendingTail_;  // the second half of a split packet
  std::int64_t tailDue_ = 0;
  bool infoSent_ = false;
  bool infoRepeated_ = false;
  bool hostHeard_ = false;
  bool garbageNext_ = true;
  std::size_t packets_ = 0, answers_ = 0, stalls_ = 0, forceCommands_ = 0;
  std::array<float, kOpenGlovesFingers> force_{};
  std::vector<std::string> commands_;
};

class FiveDtModel final : public SimulatedGlove {
 public:
  FiveDtModel(FiveDtProduct product, SimulationOptions options);
  Emission next(std::int64_t now, std::span<std::uint8_t> out) override;
  void hostWrote(std::span<const std::uint8_t>, std::int64_t) override {}
  std::size_t reportsSent() const { return reports_; }

 private:
  FiveDtProduct product_;
  std::size_t reports_ = 0;
};

class CyberGloveModel final : public SimulatedGlove {
 public:
  CyberGloveModel(std::uint8_t sensorCount, Side side, SimulationOptions options);
  Emission next(std::int64_t now, std::span<std::uint8_t> out) override;
  void hostWrote(std::span<const std::uint8_t> bytes, std::int64_t now) override;
  bool streaming() const { return streaming_; }
  std::size_t recordsSent() const { return records_; }
  std::size_t polls() const { return polls_; }

 private:
  std::size_t record(std::int64_t now, CyberGloveRecordKind kind, std::span<std::uint8_t> out);
  std::uint8_t sensorCount_;
  Side side_;
  bool streaming_ = false;
  std::size_t pendingPolls_ = 0;
  std::vector<std::uint8_t> pendingReply_;
  bool sawQuery_ = false;  // '?' seen, the query letter comes next
  bool garbageNext_ = true;
  std::size_t records_ = 0, polls_ = 0;
};

class HidGloveModel final : public SimulatedGlove {
 public:
  HidGloveModel(HidReportMap map, SimulationOptions options);
  Emission next(std::int64_t now, std::span<std::uint8_t> out) override;
  void hostWrote(std::span<const std::uint8_t>, std::int64_t) override {}

 private:
  HidReportMap map_;
  std::size_t reports_ = 0;
};

}  // namespace signwright::devices
