#include "signwright/devices/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "signwright/kernel/hand_constraint_solver.hpp"
#include "signwright/kernel/json_reader.hpp"
#include "signwright/kernel/number_format.hpp"
#include "signwright/kernel/posture_json.hpp"

namespace signwright::devices {

namespace detail {
std::string_view calibrationPosesJsonText();  // generated from devices/data/calibration_poses.json
}

namespace {

using Json = nlohmann::ordered_json;

// Poses whose summed neighbour flexion exceeds the least flexed pose's by more than this (degrees)
// reveal an abduction sensor's response to flexion; the others calibrate its spread.
constexpr float kCouplingFlexion = 20.0f;
constexpr float kSameAngle = 0.5f;  // degrees: poses whose references are this close share a point

std::string fmt(float value) {
  return formatFloat(value);
}

bool isFlexionChannel(const ChannelMeaning& meaning) {
  return meaning.kind == ChannelKind::DigitFlexion ||
         (meaning.kind == ChannelKind::Dof && isFlexionDof(meaning.dof));
}

// The digit a flexion channel bends.
std::optional<Digit> flexionDigit(const ChannelMeaning& meaning) {
  if (meaning.kind == ChannelKind::DigitFlexion) return meaning.digit;
  if (meaning.kind != ChannelKind::Dof || !isFlexionDof(meaning.dof)) return std::nullopt;
  const std::size_t offset = index(meaning.dof) - index(handFirstDof(meaning.side));
  if (offset < kThumbDofCount) return Digit::Thumb;
  return static_cast<Digit>(1 + (offset - kThumbDofCount) / kFingerDofCount);
}

// The flexion channels of the two digits an abduction channel sits between.
std::vector<std::size_t> couplingChannelsOf(const ChannelMeaning& abduction,
                                            std::span<const ChannelMeaning> meanings) {
  std::vector<std::size_t> found;
  for (std::size_t i = 0; i < meanings.size(); ++i) {
    if (meanings[i].side != abduction.side || !isFlexionChannel(meanings[i])) continue;
    const auto digit = flexionDigit(meanings[i]);
    if (digit == abduction.digit ||
        static_cast<int>(*digit) == static_cast<int>(abduction.digit) + 1) {
      found.push_back(i);
    }
  }
  return found;
}

float trimmedMean(std::vector<float> values, float trim) {
  std::sort(values.begin(), values.end());
  const auto drop = static_cast<std::size_t>(
      std::floor(static_cast<float>(values.size()) * std::clamp(trim, 0.0f, 0.45f)));
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = drop; i + drop < values.size(); ++i, ++count) sum += values[i];
  if (count == 0) return values[values.size() / 2];
  return static_cast<float>(sum / static_cast<double>(count));
}

Status validateMap(const ChannelMap& map, const std::string& where) {
  if (map.points.size() < 2)
    return Error{where + ".points: at least two [reading, degrees] points"};
  for (std::size_t i = 0; i < map.points.size(); ++i) {
    if (!std::isfinite(map.points[i][0]) || !std::isfinite(map.points[i][1])) {
      return Error{where + ".points[" + std::to_string(i) + "]: not finite"};
    }
    if (i > 0 && !(map.points[i][0] > map.points[i - 1][0])) {
      return Error{where + ".points[" + std::to_string(i) + "]: readings must increase"};
    }
  }
  if (!std::isfinite(map.coupling) || !std::isfinite(map.couplingOrigin))
    return Error{where + ".coupling: not finite"};
  return {};
}

}  // namespace

float mapReading(const ChannelMap& map, float reading) {
  const auto& p = map.points;
  if (p.size() < 2 || !std::isfinite(reading)) return reading;
  std::size_t segment = 0;
  while (segment + 2 < p.size() && reading > p[segment + 1][0]) ++segment;
  const auto& a = p[segment];
  const auto& b = p[segment + 1];
  return a[1] + (reading - a[0]) * (b[1] - a[1]) / (b[0] - a[0]);
}

const ChannelMap* CalibrationProfile::find(std::string_view channel) const {
  for (const auto& [name, map] : channels) {
    if (name == channel) return &map;
  }
  return nullptr;
}

// ---- JSON --------------------------------------------------------------------------------------

Json calibrationToJson(const CalibrationProfile& profile) {
  Json document = {
      {"format", kCalibrationFormat}, {"user", profile.user}, {"device", profile.device}};
  if (!profile.created.empty()) document["created"] = profile.created;
  document["filter"] = {{"enabled", profile.filter.enabled},
                        {"minCutoff", profile.filter.minCutoff},
                        {"beta", profile.filter.beta},
                        {"derivativeCutoff", profile.filter.derivativeCutoff}};
  Json channels = Json::object();
  for (const auto& [name, map] : profile.channels) {
    Json points = Json::array();
    for (const auto& point : map.points) points.push_back({point[0], point[1]});
    Json entry = {{"points", points}};
    if (!map.couplingChannels.empty()) {
      entry["coupling"] = map.coupling;
      entry["couplingOrigin"] = map.couplingOrigin;
      entry["couplingChannels"] = map.couplingChannels;
    }
    channels[name] = entry;
  }
  document["channels"] = channels;
  if (!profile.notes.empty()) document["notes"] = profile.notes;
  return document;
}

Result<CalibrationProfile> calibrationFromJson(const Json& document) {
  if (!document.is_object()) return Error{"a calibration must be a JSON object"};
  std::string problems;
  auto problem = [&](const std::string& line) {
    problems += (problems.empty() ? "" : "\n") + line;
  };
  CalibrationProfile profile;
  for (const auto& [key, value] : document.items()) {
    if (key != "format" && key != "user" && key != "device" && key != "created" &&
        key != "filter" && key != "channels" && key != "notes") {
      problem(key + ": unknown field");
    }
  }
  if (!document.contains("format") || document["format"] != std::string(kCalibrationFormat)) {
    problem("format: must be \"" + std::string(kCalibrationFormat) + "\"");
  }
  for (const char* key : {"user", "device", "created"}) {
    if (!document.contains(key)) continue;
    if (!document[key].is_string()) {
      problem(std::string(key) + ": must be a string");
      continue;
    }
    const std::string value = document[key].get<std::string>();
    const std::string_view name(key);
    (name == "user" ? profile.user : name == "device" ? profile.device : profile.created) = value;
  }
  if (document.contains("filter")) {
    const Json& filter = document["filter"];
    if (!filter.is_object()) {
      problem("filter: must be an object");
    } else {
      for (const auto& [key, value] : filter.items()) {
        if (key == "enabled") {
          if (!value.is_boolean()) {
            problem("filter.enabled: must be true or false");
          } else {
            profile.filter.enabled = value.get<bool>();
          }
          continue;
        }
        float* target = key == "minCutoff"          ? &profile.filter.minCutoff
                        : key == "beta"             ? &profile.filter.beta
                        : key == "derivativeCutoff" ? &profile.filter.derivativeCutoff
                                                    : nullptr;
        if (target == nullptr) {
          problem("filter." + key + ": unknown field");
        } else if (!value.is_number() || !std::isfinite(value.get<double>()) ||
                   value.get<double>() < 0 || (key != "beta" && value.get<double>() == 0)) {
          problem("filter." + key +
                  (key == "beta" ? ": must be a number >= 0" : ": must be a number > 0 (Hz)"));
        } else {
          *target = value.get<float>();
        }
      }
    }
  }
  if (document.contains("notes")) {
    const Json& notes = document["notes"];
    if (!notes.is_array() ||
        !std::all_of(notes.begin(), notes.end(), [](const Json& v) { return v.is_string(); })) {
      problem("notes: must be an array of strings");
    } else {
      profile.notes = notes.get<std::vector<std::string>>();
    }
  }
  if (!document.contains("channels") || !document["channels"].is_object()) {
    problem("channels: an object of channel maps is required");
  } else {
    for (const auto& [name, entry] : document["channels"].items()) {
      const std::string where = "channels." + name;
      if (!entry.is_object()) {
        problem(where + ": must be an object");
        continue;
      }
      ChannelMap map;
      bool ok = true;
      for (const auto& [key, value] : entry.items()) {
        if (key != "points" && key != "coupling" && key != "couplingOrigin" &&
            key != "couplingChannels") {
          problem(where + "." + key + ": unknown field");
          ok = false;
        }
      }
      if (!entry.contains("points") || !entry["points"].is_array()) {
        problem(where + ".points: an array of [reading, degrees] pairs is required");
        continue;
      }
      for (std::size_t i = 0; i < entry["points"].size(); ++i) {
        const Json& point = entry["points"][i];
        if (!point.is_array() || point.size() != 2 || !point[0].is_number() ||
            !point[1].is_number()) {
          problem(where + ".points[" + std::to_string(i) + "]: must be [reading, degrees]");
          ok = false;
          continue;
        }
        map.points.push_back({point[0].get<float>(), point[1].get<float>()});
      }
      if (entry.contains("coupling")) {
        if (!entry["coupling"].is_number()) {
          problem(where + ".coupling: must be a number");
          ok = false;
        } else {
          map.coupling = entry["coupling"].get<float>();
        }
      }
      if (entry.contains("couplingOrigin")) {
        if (!entry["couplingOrigin"].is_number()) {
          problem(where + ".couplingOrigin: must be a number (degrees)");
          ok = false;
        } else {
          map.couplingOrigin = entry["couplingOrigin"].get<float>();
        }
      }
      if (entry.contains("couplingChannels")) {
        const Json& list = entry["couplingChannels"];
        if (!list.is_array() ||
            !std::all_of(list.begin(), list.end(), [](const Json& v) { return v.is_string(); })) {
          problem(where + ".couplingChannels: must be an array of channel names");
          ok = false;
        } else {
          map.couplingChannels = list.get<std::vector<std::string>>();
        }
      }
      if (ok) {
        if (Status valid = validateMap(map, where); !valid) {
          problem(valid.error().message);
          continue;
        }
        profile.channels.emplace_back(name, std::move(map));
      }
    }
  }
  if (!problems.empty()) return Error{problems};
  return profile;
}

// ---- Poses -------------------------------------------------------------------------------------

const plugin::CalibrationPose* CalibrationPoseSet::find(std::string_view id) const {
  for (const plugin::CalibrationPose& pose : poses) {
    if (pose.id == id) return &pose;
  }
  return nullptr;
}

Result<CalibrationPoseSet> parseCalibrationPoses(std::string_view text) {
  if (auto problem = jsonLimitProblem(text)) return Error{"calibration poses: " + *problem};
  const Json document = Json::parse(text, nullptr, false);
  if (document.is_discarded() || !document.is_object())
    return Error{"calibration poses: not a JSON object"};
  if (!document.contains("format") || document["format"] != std::string(kCalibrationPosesFormat)) {
    return Error{"format: must be \"" + std::string(kCalibrationPosesFormat) + "\""};
  }
  if (!document.contains("poses") || !document["poses"].is_array() || document["poses"].empty()) {
    return Error{"poses: a non-empty array is required"};
  }
  CalibrationPoseSet set;
  std::string problems;
  const Json& poses = document["poses"];
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::string where = "poses[" + std::to_string(i) + "]";
    const Json& entry = poses[i];
    if (!entry.is_object() || !entry.contains("id") || !entry["id"].is_string() ||
        !entry.contains("instruction") || !entry["instruction"].is_string() ||
        !entry.contains("posture")) {
      problems += (problems.empty() ? "" : "\n") + where + ": needs id, instruction and posture";
      continue;
    }
    auto posture = postureFromJson(entry["posture"],
                                   {.requireFormat = false, .pathPrefix = where + ".posture."});
    if (!posture.ok()) {
      problems += (problems.empty() ? "" : "\n") + posture.error().message;
      continue;
    }
    Posture reference = std::move(posture).value();
    // A left hand takes the right hand's numbers (one hand configuration for both sides).
    applyHandConfiguration(reference, Side::Left, handConfiguration(reference, Side::Right));
    solvePosture(reference);
    set.poses.push_back(
        {entry["id"].get<std::string>(), entry["instruction"].get<std::string>(), reference});
    set.optional.push_back(entry.value("optional", false));
  }
  if (!problems.empty()) return Error{problems};
  return set;
}

const CalibrationPoseSet& bundledCalibrationPoses() {
  static const CalibrationPoseSet poses = [] {
    auto parsed = parseCalibrationPoses(detail::calibrationPosesJsonText());
    // The bundled file is checked by the tests; a broken one is a build defect.
    return parsed.ok() ? std::move(parsed).value() : CalibrationPoseSet{};
  }();
  return poses;
}

// ---- Defaults ----------------------------------------------------------------------------------

std::optional<ChannelMap> defaultChannelMap(const ChannelMeaning& meaning,
                                            const CalibrationPoseSet& poses) {
  if (!meaning.isHand()) return std::nullopt;
  const plugin::CalibrationPose* fist = poses.find("fist");
  const plugin::CalibrationPose* spread = poses.find("spread");
  ChannelMap map;
  if (isFlexionChannel(meaning)) {
    float full = fist != nullptr ? channelAngle(meaning, fist->reference) : 0.0f;
    if (full < 1.0f) full = meaning.kind == ChannelKind::Dof ? dofInfo(meaning.dof).max : 90.0f;
    map.points = {{0.0f, 0.0f}, {1.0f, full}};
    return map;
  }
  if (meaning.kind == ChannelKind::Abduction) {
    float full = spread != nullptr ? channelAngle(meaning, spread->reference) : 0.0f;
    if (full < 1.0f) full = 20.0f;
    map.points = {{0.0f, 0.0f}, {1.0f, full}};
    return map;
  }
  const DofInfo& info = dofInfo(meaning.dof);
  if (info.min < 0.0f && info.max > 0.0f) {
    map.points = {{0.0f, info.min}, {0.5f, 0.0f}, {1.0f, info.max}};
  } else {
    map.points = {{0.0f, info.min}, {1.0f, info.max}};
  }
  return map;
}

CalibrationProfile defaultCalibration(std::span<const std::string> channels) {
  CalibrationProfile profile;
  for (const std::string& name : channels) {
    if (auto map = defaultChannelMap(parseChannelName(name)))
      profile.channels.emplace_back(name, std::move(*map));
  }
  return profile;
}

// ---- Fitting -----------------------------------------------------------------------------------

Result<CalibrationFit> fitCalibration(std::span<const std::string> channels,
                                      std::span<const plugin::CalibrationRecording> recordings,
                                      const CalibrationPoseSet& poses,
                                      const CalibrationFitOptions& options) {
  CalibrationFit fit;
  std::string problems;
  auto problem = [&](const std::string& line) {
    problems += (problems.empty() ? "" : "\n") + line;
  };
  std::vector<const plugin::CalibrationPose*> recorded;
  for (std::size_t r = 0; r < recordings.size(); ++r) {
    const plugin::CalibrationPose* pose = poses.find(recordings[r].pose);
    if (pose == nullptr)
      problem("recordings[" + std::to_string(r) + "]: '" + recordings[r].pose +
              "' is not a calibration pose");
    if (recordings[r].samples.empty()) problem("recordings[" + std::to_string(r) + "]: no samples");
    recorded.push_back(pose);
  }
  if (!problems.empty()) return Error{problems};
  for (std::size_t p = 0; p < poses.poses.size(); ++p) {
    const bool given = std::any_of(
        recordings.begin(), recordings.end(),
        [&](const plugin::CalibrationRecording& r) { return r.pose == poses.poses[p].id; });
    if (!given && !poses.optional[p])
      fit.notes.push_back("pose '" + poses.poses[p].id + "' was not recorded");
  }

  std::vector<ChannelMeaning> meanings;
  for (const std::string& name : channels) meanings.push_back(parseChannelName(name));

  for (std::size_t c = 0; c < channels.size(); ++c) {
    const ChannelMeaning& meaning = meanings[c];
    if (!meaning.isHand()) continue;
    const std::string& name = channels[c];
    std::vector<std::size_t> coupled;
    if (meaning.kind == ChannelKind::Abduction) coupled = couplingChannelsOf(meaning, meanings);

    struct Observation {
      float reading;
      float angle;
      float neighbourFlexion;
      std::string pose;
    };
    std::vector<Observation> observations;
    for (std::size_t r = 0; r < recordings.size(); ++r) {
      std::vector<float> readings;
      for (const plugin::DeviceSample& sample : recordings[r].samples) {
        if (c < sample.channelCount && std::isfinite(sample.values[c]))
          readings.push_back(sample.values[c]);
      }
      if (readings.empty()) continue;
      float neighbour = 0.0f;
      for (std::size_t k : coupled) neighbour += channelAngle(meanings[k], recorded[r]->reference);
      observations.push_back({trimmedMean(std::move(readings), options.trim),
                              channelAngle(meaning, recorded[r]->reference), neighbour,
                              recordings[r].pose});
    }
    const auto fallback = defaultChannelMap(meaning, poses);
    if (observations.empty()) {
      fit.notes.push_back(name + ": no readings; the default map is kept");
      fit.profile.channels.emplace_back(name, *fallback);
      continue;
    }

    // Points from the poses that calibrate the channel itself (for abduction: the least flexed
    // ones; the more flexed ones show the sensor's response to flexion).
    float leastFlexion = std::numeric_limits<float>::infinity();
    for (const Observation& o : observations)
      leastFlexion = std::min(leastFlexion, o.neighbourFlexion);
    auto flexed = [&](const Observation& o) {
      return meaning.kind == ChannelKind::Abduction && !coupled.empty() &&
             o.neighbourFlexion - leastFlexion > kCouplingFlexion;
    };
    std::vector<Observation> points;
    float origin = 0.0f;
    std::size_t originCount = 0;
    for (const Observation& o : observations) {
      if (flexed(o)) continue;
      origin += o.neighbourFlexion;
      ++originCount;
      auto same = std::find_if(points.begin(), points.end(), [&](const Observation& p) {
        return std::fabs(p.angle - o.angle) < kSameAngle;
      });
      if (same == points.end()) {
        points.push_back(o);
      } else {
        same->reading = 0.5f * (same->reading + o.reading);
        same->pose += "+" + o.pose;
      }
    }
    std::sort(points.begin(), points.end(),
              [](const Observation& a, const Observation& b) { return a.reading < b.reading; });
    ChannelMap map;
    bool bad = false;
    for (std::size_t i = 1; i < points.size(); ++i) {
      if (points[i].reading - points[i - 1].reading < options.minimumChange) {
        problem(name + ": the readings of " + points[i - 1].pose + " and " + points[i].pose +
                " are the same (" + fmt(points[i].reading) + "): the sensor did not move");
        bad = true;
        break;
      }
    }
    if (!bad && points.size() >= 3) {
      const bool rising = points[1].angle > points[0].angle;
      for (std::size_t i = 1; i < points.size(); ++i) {
        if ((points[i].angle > points[i - 1].angle) != rising) {
          problem(name + ": the readings do not follow the poses (" + points[i - 1].pose + " " +
                  fmt(points[i - 1].reading) + ", " + points[i].pose + " " +
                  fmt(points[i].reading) + "): was each pose held?");
          bad = true;
          break;
        }
      }
    }
    if (bad) continue;
    if (points.empty()) {
      fit.notes.push_back(name + ": no pose calibrates it; the default map is kept");
      fit.profile.channels.emplace_back(name, *fallback);
      continue;
    }
    if (points.size() == 1) {
      // One reference angle only (a wrist sensor in these poses): keep the default sensitivity and
      // calibrate the offset.
      map = *fallback;
      const float shift = points[0].angle - mapReading(map, points[0].reading);
      for (auto& point : map.points) point[1] += shift;
      fit.notes.push_back(name + ": every pose has the same angle (" + fmt(points[0].angle) +
                          " degrees); only its offset was calibrated");
    } else {
      for (const Observation& p : points) map.points.push_back({p.reading, p.angle});
    }
    if (!coupled.empty()) {
      for (std::size_t k : coupled) map.couplingChannels.push_back(channels[k]);
      map.couplingOrigin = originCount > 0 ? origin / static_cast<float>(originCount) : 0.0f;
      double num = 0.0;
      double den = 0.0;
      for (const Observation& o : observations) {
        if (!flexed(o)) continue;
        const double beyond = o.neighbourFlexion - map.couplingOrigin;
        num += static_cast<double>(mapReading(map, o.reading) - o.angle) * beyond;
        den += beyond * beyond;
      }
      if (den > 0.0) {
        map.coupling = static_cast<float>(num / den);
      } else {
        fit.notes.push_back(
            name + ": no flexed pose was recorded; flexion cross-coupling is not corrected");
      }
    }
    fit.profile.channels.emplace_back(name, std::move(map));
  }
  if (!problems.empty()) return Error{problems};
  fit.profile.notes = fit.notes;
  return fit;
}

// ---- Runtime -----------------------------------------------------------------------------------

Result<ChannelCalibrator> ChannelCalibrator::build(const CalibrationProfile& profile,
                                                   std::span<const std::string> channels) {
  ChannelCalibrator calibrator;
  std::string problems;
  const std::size_t n = channels.size();
  calibrator.kinds_.assign(n, 0);
  calibrator.pointFirst_.assign(n, 0);
  calibrator.pointCount_.assign(n, 0);
  calibrator.coupling_.assign(n, 0.0f);
  calibrator.couplingOrigin_.assign(n, 0.0f);
  calibrator.couplingFirst_.assign(n, 0);
  calibrator.couplingCount_.assign(n, 0);
  for (std::size_t c = 0; c < n; ++c) {
    const ChannelMap* stored = profile.find(channels[c]);
    std::optional<ChannelMap> map;
    if (stored != nullptr) {
      map = *stored;
    } else {
      map = defaultChannelMap(parseChannelName(channels[c]));
    }
    if (!map) continue;
    if (Status valid = validateMap(*map, "channels." + channels[c]); !valid) {
      problems += (problems.empty() ? "" : "\n") + valid.error().message;
      continue;
    }
    calibrator.kinds_[c] = 1;
    calibrator.pointFirst_[c] = static_cast<std::uint32_t>(calibrator.pointReading_.size());
    calibrator.pointCount_[c] = static_cast<std::uint32_t>(map->points.size());
    for (const auto& point : map->points) {
      calibrator.pointReading_.push_back(point[0]);
      calibrator.pointDegrees_.push_back(point[1]);
    }
    if (map->coupling != 0.0f && !map->couplingChannels.empty()) {
      calibrator.coupling_[c] = map->coupling;
      calibrator.couplingOrigin_[c] = map->couplingOrigin;
      calibrator.couplingFirst_[c] = static_cast<std::uint32_t>(calibrator.couplingIndex_.size());
      for (const std::string& name : map->couplingChannels) {
        const auto it = std::find(channels.begin(), channels.end(), name);
        if (it == channels.end()) {
          problems += std::string(problems.empty() ? "" : "\n") + "channels." + channels[c] +
                      ".couplingChannels: '" + name + "' is not a channel of the device";
          continue;
        }
        calibrator.couplingIndex_.push_back(static_cast<std::uint32_t>(it - channels.begin()));
      }
      calibrator.couplingCount_[c] = static_cast<std::uint32_t>(calibrator.couplingIndex_.size()) -
                                     calibrator.couplingFirst_[c];
    }
  }
  if (!problems.empty()) return Error{problems};
  return calibrator;
}

void ChannelCalibrator::apply(std::span<const float> raw, std::span<float> degrees) const {
  const std::size_t n = std::min({raw.size(), degrees.size(), kinds_.size()});
  for (std::size_t c = 0; c < n; ++c) {
    const float reading = raw[c];
    if (kinds_[c] == 0 || !std::isfinite(reading)) {
      degrees[c] = reading;
      continue;
    }
    const float* x = pointReading_.data() + pointFirst_[c];
    const float* y = pointDegrees_.data() + pointFirst_[c];
    const std::uint32_t count = pointCount_[c];
    std::uint32_t segment = 0;
    while (segment + 2 < count && reading > x[segment + 1]) ++segment;
    degrees[c] = y[segment] + (reading - x[segment]) * (y[segment + 1] - y[segment]) /
                                  (x[segment + 1] - x[segment]);
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (couplingCount_[c] == 0 || !std::isfinite(degrees[c])) continue;
    float flexion = 0.0f;
    for (std::uint32_t k = 0; k < couplingCount_[c]; ++k)
      flexion += degrees[couplingIndex_[couplingFirst_[c] + k]];
    if (std::isfinite(flexion)) degrees[c] -= coupling_[c] * (flexion - couplingOrigin_[c]);
  }
}

}  // namespace signwright::devices
