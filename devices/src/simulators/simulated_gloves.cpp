#include "signwright/devices/simulators/simulated_gloves.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace signwright::devices {

namespace {

using Json = nlohmann::ordered_json;

constexpr std::int64_t kSecond = 1'000'000'000;
// Arduino's Serial.readBytesUntil gives up after the stream timeout, 1000 ms by default.
constexpr std::int64_t kLockStepTimeout = kSecond;
constexpr std::int64_t kSplitDelay = 200'000;  // 0.2 ms between the halves of a split packet

std::int64_t periodOf(double rate) {
  return static_cast<std::int64_t>(std::llround(1e9 / rate));
}

std::uint16_t toAnalog(float reading, std::uint16_t max) {
  return static_cast<std::uint16_t>(
      std::lround(std::clamp(reading, 0.0f, 1.0f) * static_cast<float>(max)));
}

// A limit as people write it: 0.5, 4294967295, 1e+06 (the shortest text that reads back).
std::string readable(double value) {
  char text[32];
  const auto written = std::to_chars(text, text + sizeof text, value);
  return std::string(text, written.ptr);
}

bool every(std::size_t n, std::size_t count) {
  return n > 0 && (count + 1) % n == 0;
}

}  // namespace

Result<SimulationOptions> parseSimulationOptions(const Json& json) {
  SimulationOptions options;
  if (json.is_null()) {
    auto demo = HandMotion::named("demo");
    options.motion = std::move(demo).value();
    return options;
  }
  if (!json.is_object()) return Error{"simulation: must be an object"};
  std::string problems;
  auto problem = [&](const std::string& line) {
    problems += (problems.empty() ? "" : "\n") + line;
  };
  auto number = [&](const char* key, double low, double high) -> std::optional<double> {
    if (!json.contains(key)) return std::nullopt;
    const Json& value = json[key];
    if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < low ||
        value.get<double>() > high) {
      problem(std::string("simulation.") + key + ": a number in [" + readable(low) + ", " +
              readable(high) + "]");
      return std::nullopt;
    }
    return value.get<double>();
  };
  auto flag = [&](const char* key, bool& target) {
    if (!json.contains(key)) return;
    if (!json[key].is_boolean()) {
      problem(std::string("simulation.") + key + ": true or false");
      return;
    }
    target = json[key].get<bool>();
  };
  static const char* kKeys[] = {"motion",       "hold",        "seed",        "noise",
                                "rate",         "unplugAfter", "replugAfter", "garbageEvery",
                                "splitPackets", "emptyEvery",  "shortEvery",  "maxAnalog",
                                "lockStep",     "baud",        "info",        "splay",
                                "joints",       "side",        "sensors"};
  for (const auto& item : json.items()) {
    const std::string& key = item.key();  // a name, not a binding: lambdas capture it (clang 14)
    if (std::none_of(std::begin(kKeys), std::end(kKeys), [&](const char* k) { return key == k; })) {
      problem("simulation." + key + ": unknown option");
    }
  }
  const double hold = number("hold", 0.1, 60.0).value_or(3.0);
  auto motion = HandMotion::fromJson(json.contains("motion") ? json["motion"] : Json("demo"), hold);
  if (!motion.ok()) {
    problem("simulation." + motion.error().message);
  } else {
    options.motion = std::move(motion).value();
  }
  if (auto seed = number("seed", 0, 4294967295.0))
    options.sensors.seed = static_cast<std::uint32_t>(*seed);
  if (auto noise = number("noise", 0, 0.5)) options.sensors.noise = static_cast<float>(*noise);
  if (auto rate = number("rate", 1, 10000)) options.rate = *rate;
  options.unplugAfter = number("unplugAfter", 0, 86400);
  if (auto replug = number("replugAfter", 0, 86400)) options.replugAfter = *replug;
  if (auto n = number("garbageEvery", 0, 1e6)) options.garbageEvery = static_cast<std::size_t>(*n);
  if (auto n = number("emptyEvery", 0, 1e6)) options.emptyEvery = static_cast<std::size_t>(*n);
  if (auto n = number("shortEvery", 0, 1e6)) options.shortEvery = static_cast<std::size_t>(*n);
  if (auto max = number("maxAnalog", 1, 65535))
    options.maxAnalog = static_cast<std::uint16_t>(*max);
  if (auto baud = number("baud", 50, 4000000)) options.baud = static_cast<std::uint32_t>(*baud);
  flag("splitPackets", options.splitPackets);
  flag("lockStep", options.lockStep);
  flag("info", options.info);
  flag("splay", options.splay);
  flag("joints", options.joints);
  if (json.contains("side")) {
    if (json["side"] == "right") {
      options.side = Side::Right;
    } else if (json["side"] == "left") {
      options.side = Side::Left;
    } else {
      problem("simulation.side: \"right\" or \"left\"");
    }
  }
  if (auto sensors = number("sensors", 1, 64))
    options.sensorCount = static_cast<std::uint8_t>(*sensors);
  if (!problems.empty()) return Error{problems};
  return options;
}

// ---- SimulatedGlove -----------------------------------------------------------------------------

bool SimulatedGlove::unplugged(std::int64_t now) {
  if (start_ < 0) start_ = nextDue_ = now;
  return options_.unplugAfter &&
         now >= start_ + static_cast<std::int64_t>(*options_.unplugAfter * 1e9);
}

std::int64_t SimulatedGlove::takeDue(std::int64_t now, double packetsPerSecond) {
  const std::int64_t at = nextDue_;
  nextDue_ = std::max(nextDue_ + periodOf(packetsPerSecond), now);
  return at;
}

void SimulatedGlove::read(std::int64_t at, std::span<float> readings) {
  sensors_.read(options_.motion.at(static_cast<double>(at - start_) * 1e-9), readings);
}

// ---- OpenGloves ---------------------------------------------------------------------------------

OpenGlovesModel::OpenGlovesModel(SimulationOptions options)
    : SimulatedGlove(openGlovesChannels(options.side.value_or(Side::Right)), std::move(options)) {
  fromHost_.reset(true);
}

std::size_t OpenGlovesModel::emitPacket(std::int64_t now, std::span<std::uint8_t> out) {
  std::array<float, kOpenGlovesChannelCount> readings{};
  read(now, readings);
  OpenGlovesInput input;
  const std::uint16_t max = options_.maxAnalog;
  for (std::size_t f = 0; f < kOpenGlovesFingers; ++f) {
    input.curl[f] = toAnalog(readings[f], max);
    if (options_.splay) input.splay[f] = toAnalog(readings[kOpenGlovesSplayChannel + f], max);
    if (options_.joints) {
      for (std::size_t j = 0; j < 3; ++j)
        input.joint[f][j] = toAnalog(readings[kOpenGlovesJointChannel + f * 4 + j], max);
    }
  }
  input.curlPresent = 0x1F;
  input.splayPresent = options_.splay ? 0x1F : 0;
  // Per-joint curls: joints 1 and 2 as keys; joint 0 is what the finger's letter carries.
  if (options_.joints) {
    for (std::size_t f = 0; f < kOpenGlovesFingers; ++f) {
      input.curl[f] = input.joint[f][0];
      input.jointPresent |= 0b0110u << (f * kOpenGlovesJoints);
    }
  }
  input.joystickX = input.joystickY = static_cast<std::uint16_t>(max / 2);
  input.joystickXPresent = input.joystickYPresent = true;
  input.triggerPresent = true;
  const std::size_t size =
      encodeOpenGloves(input, {reinterpret_cast<char*>(out.data()), out.size()});
  return size;
}

DeviceModel::Emission OpenGlovesModel::next(std::int64_t now, std::span<std::uint8_t> out) {
  if (unplugged(now)) return {now, 0, true};
  if (!pendingTail_.empty()) {
    if (now < tailDue_) return {tailDue_, 0, false};
    const std::size_t size = std::min(out.size(), pendingTail_.size());
    std::copy_n(pendingTail_.begin(), size, out.begin());
    pendingTail_.clear();
    return {tailDue_, size, false};
  }
  if (waitingSince_ >= 0) {
    if (now < waitingSince_ + kLockStepTimeout) return {waitingSince_ + kLockStepTimeout, 0, false};
    ++stalls_;  // the host never answered: the firmware gives up waiting and samples again
    waitingSince_ = -1;
  }
  if (now < nextDue_) return {nextDue_, 0, false};
  std::size_t size = 0;
  // The info packet goes out when the firmware starts, and once more when it first hears from the
  // host: a host that opened the port after the start would have missed it.
  if (options_.info && (!infoSent_ || (hostHeard_ && !infoRepeated_))) {
    infoRepeated_ = infoSent_;
    infoSent_ = true;
    OpenGlovesInfo info;
    info.firmwareVersion = 42;
    info.deviceType = 0;
    info.hand = options_.side.value_or(Side::Right) == Side::Right ? 1u : 0u;
    size = encodeOpenGlovesInfo(info, {reinterpret_cast<char*>(out.data()), out.size()});
    return {now, size, false};
  }
  if (every(options_.garbageEvery, packets_) && pendingTail_.empty() && waitingSince_ < 0 &&
      garbageNext_) {
    garbageNext_ = false;
    static constexpr char kGarbage[] = "~#%@!x?\n";
    size = std::min(out.size(), sizeof kGarbage - 1);
    std::memcpy(out.data(), kGarbage, size);
    return {now, size, false};
  }
  garbageNext_ = true;
  size = emitPacket(now, out);
  ++packets_;
  // On the firmware's schedule; after a long stall (a host that stopped answering) it starts anew.
  const std::int64_t period = periodOf(rate(100.0));
  nextDue_ = nextDue_ + period < now - 10 * period ? now + period : nextDue_ + period;
  if (options_.lockStep) waitingSince_ = now;
  if (options_.splitPackets && size > 2) {
    const std::size_t half = size / 2;
    pendingTail_.assign(out.begin() + static_cast<std::ptrdiff_t>(half),
                        out.begin() + static_cast<std::ptrdiff_t>(size));
    tailDue_ = now + kSplitDelay;
    size = half;
  }
  return {now, size, false};
}

void OpenGlovesModel::hostWrote(std::span<const std::uint8_t> bytes, std::int64_t now) {
  fromHost_.feed(bytes, [&](std::string_view line) {
    ++answers_;
    hostHeard_ = true;
    if (waitingSince_ >= 0) {
      waitingSince_ = -1;
      nextDue_ = std::max(nextDue_, now);
    }
    if (decodeForceFeedback(line, force_)) {
      ++forceCommands_;
    } else if (!line.empty() && line.front() == 'Z') {
      commands_.emplace_back(line.substr(1));
    }
  });
}

// ---- 5DT ----------------------------------------------------------------------------------------

FiveDtModel::FiveDtModel(FiveDtProduct product, SimulationOptions options)
    : SimulatedGlove(fiveDtChannels(product), std::move(options)), product_(product) {}

DeviceModel::Emission FiveDtModel::next(std::int64_t now, std::span<std::uint8_t> out) {
  if (unplugged(now)) return {now, 0, true};
  if (now < nextDue_) return {nextDue_, 0, false};
  const std::int64_t at = takeDue(now, rate(75.0));
  std::array<std::uint8_t, kFiveDtReportSize> report{};
  const std::size_t count = reports_++;
  std::size_t size = kFiveDtReportSize;
  if (every(options_.emptyEvery, count)) {
    // all zero
  } else if (every(options_.shortEvery, count)) {
    size = kFiveDtReportSize / 2;
    std::fill(report.begin(), report.begin() + static_cast<std::ptrdiff_t>(size),
              std::uint8_t{0x11});
  } else if (every(options_.garbageEvery, count)) {
    std::fill(report.begin(), report.end(), std::uint8_t{0xFF});
  } else {
    std::array<float, 14> readings{};
    read(at, readings);
    FiveDtValues values{};
    for (std::size_t s = 0; s < product_.sensors; ++s) {
      values[fiveDtSensorIndex(product_.sensors, s)] = toAnalog(readings[s], kFiveDtMaxValue);
    }
    // A glove never reads exactly 0 on every sensor; keep one bit on so a flat, ideal hand is not
    // mistaken for an empty report.
    if (std::all_of(values.begin(), values.end(), [](std::uint16_t v) { return v == 0; }))
      values[0] = 1;
    encodeFiveDtReport(values, report);
  }
  size = std::min(size, out.size());
  std::copy_n(report.begin(), size, out.begin());
  return {at, size, false};
}

// ---- CyberGlove ---------------------------------------------------------------------------------

CyberGloveModel::CyberGloveModel(std::uint8_t sensorCount, Side side, SimulationOptions options)
    : SimulatedGlove(cyberGloveChannels(sensorCount == 18 ? 18 : 22, side), std::move(options)),
      sensorCount_(sensorCount == 18 ? 18 : 22),
      side_(side) {}

std::size_t CyberGloveModel::record(std::int64_t now, CyberGloveRecordKind kind,
                                    std::span<std::uint8_t> out) {
  std::array<float, kCyberGloveMaxSensors> readings{};
  read(now, readings);
  std::array<std::uint8_t, kCyberGloveMaxSensors> bytes{};
  for (std::size_t s = 0; s < sensorCount_; ++s) {
    bytes[s] =
        static_cast<std::uint8_t>(std::lround(1.0f + std::clamp(readings[s], 0.0f, 1.0f) * 254.0f));
  }
  ++records_;
  return encodeCyberGloveRecord(kind, {bytes.data(), sensorCount_}, nullptr, out);
}

DeviceModel::Emission CyberGloveModel::next(std::int64_t now, std::span<std::uint8_t> out) {
  if (unplugged(now)) return {now, 0, true};
  if (!pendingReply_.empty()) {
    const std::size_t size = std::min(out.size(), pendingReply_.size());
    std::copy_n(pendingReply_.begin(), size, out.begin());
    pendingReply_.erase(pendingReply_.begin(),
                        pendingReply_.begin() + static_cast<std::ptrdiff_t>(size));
    return {now, size, false};
  }
  if (pendingPolls_ > 0) {
    --pendingPolls_;
    ++polls_;
    return {now, record(now, CyberGloveRecordKind::Poll, out), false};
  }
  if (!streaming_) return {kNever, 0, false};
  if (now < nextDue_) return {nextDue_, 0, false};
  takeDue(now, rate(100.0));
  if (every(options_.garbageEvery, records_) && garbageNext_) {
    garbageNext_ = false;
    nextDue_ = now;  // the record follows right after the noise
    static constexpr std::uint8_t kNoise[] = {0x7F, 0x81, 0x92, 0xA5};
    const std::size_t size = std::min(out.size(), sizeof kNoise);
    std::copy_n(kNoise, size, out.begin());
    return {now, size, false};
  }
  garbageNext_ = true;
  std::size_t size = record(now, CyberGloveRecordKind::Stream, out);
  if (options_.splitPackets && size > 2) {
    pendingReply_.assign(out.begin() + static_cast<std::ptrdiff_t>(size / 2),
                         out.begin() + static_cast<std::ptrdiff_t>(size));
    size /= 2;
  }
  return {now, size, false};
}

void CyberGloveModel::hostWrote(std::span<const std::uint8_t> bytes, std::int64_t now) {
  for (std::uint8_t byte : bytes) {
    if (sawQuery_) {
      sawQuery_ = false;
      if (byte == 'S') {
        pendingReply_.insert(pendingReply_.end(), {'?', 'S', sensorCount_, 0});
      } else {
        pendingReply_.insert(pendingReply_.end(), {'e', '?', 0});
      }
      continue;
    }
    switch (byte) {
      case kCyberGlovePoll:
        ++pendingPolls_;
        break;
      case kCyberGloveStream:
        streaming_ = true;
        nextDue_ = now;
        break;
      case kCyberGloveStopStream:
        streaming_ = false;
        break;
      case '?':
        sawQuery_ = true;
        break;
      case '\r':
      case '\n':
      case ' ':
        break;
      default:
        pendingReply_.insert(pendingReply_.end(), {'e', '?', 0});
        break;
    }
  }
}

// ---- Generic HID
// ---------------------------------------------------------------------------------

HidGloveModel::HidGloveModel(HidReportMap map, SimulationOptions options)
    : SimulatedGlove(map.channels(), std::move(options)), map_(std::move(map)) {}

DeviceModel::Emission HidGloveModel::next(std::int64_t now, std::span<std::uint8_t> out) {
  if (unplugged(now)) return {now, 0, true};
  if (now < nextDue_) return {nextDue_, 0, false};
  const std::int64_t at = takeDue(now, rate(map_.sampleRate > 0.0 ? map_.sampleRate : 100.0));
  const std::size_t count = reports_++;
  std::vector<std::uint8_t> report(map_.reportSize, 0);
  std::size_t size = map_.reportSize;
  if (every(options_.shortEvery, count)) {
    size = map_.reportSize / 2;
  } else if (every(options_.garbageEvery, count) && map_.reportId) {
    report[0] = static_cast<std::uint8_t>(*map_.reportId + 1);
  } else {
    std::vector<float> readings(map_.fields.size());
    read(at, readings);
    encodeHidReport(map_, readings, report);
  }
  size = std::min(size, out.size());
  std::copy_n(report.begin(), size, out.begin());
  return {at, size, false};
}

}  // namespace signwright::devices
