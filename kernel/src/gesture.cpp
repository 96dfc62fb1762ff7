#include "signwright/kernel/gesture.hpp"

#include <algorithm>
#include <cmath>

#include "signwright/kernel/json_reader.hpp"
#include "signwright/kernel/number_format.hpp"
#include "signwright/kernel/posture_json.hpp"

namespace signwright {

using Json = nlohmann::ordered_json;

namespace {

std::string seconds(double time) {
  return formatFloat(static_cast<float>(time)) + " s";
}

std::string keyName(std::size_t index, double time) {
  return "keyframes[" + std::to_string(index) + "] (" + seconds(time) + ")";
}

bool hasTime(const Gesture& gesture, double time, std::size_t except = SIZE_MAX) {
  for (std::size_t i = 0; i < gesture.keyframes.size(); ++i) {
    if (i != except && gesture.keyframes[i].time == time) return true;
  }
  return false;
}

std::size_t insertionIndex(const Gesture& gesture, double time) {
  return static_cast<std::size_t>(
      std::upper_bound(gesture.keyframes.begin(), gesture.keyframes.end(), time,
                       [](double t, const Keyframe& k) { return t < k.time; }) -
      gesture.keyframes.begin());
}

Error badIndex(std::size_t index, const Gesture& gesture) {
  return Error{"keyframes[" + std::to_string(index) + "]: no such keyframe (the gesture has " +
               std::to_string(gesture.keyframes.size()) + ")"};
}

bool validTime(double time) {
  return std::isfinite(time) && time >= 0.0 && time <= kMaxGestureSeconds;
}

// "in [0, 3600]": the times validTime takes.
std::string timeRange() {
  return "in [0, " + formatFloat(static_cast<float>(kMaxGestureSeconds)) + "]";
}

}  // namespace

Gesture Gesture::makeDefault() {
  Gesture gesture;
  gesture.keyframes = {{0.0, Posture::neutral()}, {2.0, Posture::neutral()}};
  return gesture;
}

Status validateGesture(const Gesture& gesture) {
  std::string problems;
  if (gesture.keyframes.empty())
    appendProblem(problems, "keyframes: a gesture needs at least one keyframe");
  for (std::size_t i = 0; i < gesture.keyframes.size(); ++i) {
    const double time = gesture.keyframes[i].time;
    if (!validTime(time)) {
      appendProblem(problems, "keyframes[" + std::to_string(i) +
                                  "].time: must be a number of seconds " + timeRange());
      continue;
    }
    if (i > 0 && validTime(gesture.keyframes[i - 1].time) &&
        !(time > gesture.keyframes[i - 1].time)) {
      appendProblem(problems, keyName(i, time) + " must come after " +
                                  keyName(i - 1, gesture.keyframes[i - 1].time));
    }
  }
  if (!problems.empty()) return Error{problems};
  return {};
}

Result<GestureEdit> applyEdit(Gesture& gesture, const GestureEdit& edit) {
  struct Visitor {
    Gesture& gesture;
    Result<GestureEdit> operator()(const InsertKeyframe& e) const {
      if (!validTime(e.keyframe.time))
        return Error{"insert: time must be a number of seconds " + timeRange()};
      if (hasTime(gesture, e.keyframe.time)) {
        return Error{"insert: a keyframe already exists at " + seconds(e.keyframe.time)};
      }
      const std::size_t at = insertionIndex(gesture, e.keyframe.time);
      gesture.keyframes.insert(gesture.keyframes.begin() + static_cast<std::ptrdiff_t>(at),
                               e.keyframe);
      return GestureEdit{DeleteKeyframe{at}};
    }
    Result<GestureEdit> operator()(const ReplaceKeyframe& e) const {
      if (e.index >= gesture.keyframes.size()) return badIndex(e.index, gesture);
      Posture previous = gesture.keyframes[e.index].posture;
      gesture.keyframes[e.index].posture = e.posture;
      return GestureEdit{ReplaceKeyframe{e.index, std::move(previous)}};
    }
    Result<GestureEdit> operator()(const DeleteKeyframe& e) const {
      if (e.index >= gesture.keyframes.size()) return badIndex(e.index, gesture);
      if (gesture.keyframes.size() == 1)
        return Error{"delete: a gesture keeps at least one keyframe"};
      Keyframe removed = gesture.keyframes[e.index];
      gesture.keyframes.erase(gesture.keyframes.begin() + static_cast<std::ptrdiff_t>(e.index));
      return GestureEdit{InsertKeyframe{std::move(removed)}};
    }
    Result<GestureEdit> operator()(const MoveKeyframe& e) const {
      if (e.index >= gesture.keyframes.size()) return badIndex(e.index, gesture);
      if (!validTime(e.time)) return Error{"move: time must be a number of seconds " + timeRange()};
      if (hasTime(gesture, e.time, e.index))
        return Error{"move: a keyframe already exists at " + seconds(e.time)};
      Keyframe moved = gesture.keyframes[e.index];
      const double oldTime = moved.time;
      gesture.keyframes.erase(gesture.keyframes.begin() + static_cast<std::ptrdiff_t>(e.index));
      moved.time = e.time;
      const std::size_t at = insertionIndex(gesture, e.time);
      gesture.keyframes.insert(gesture.keyframes.begin() + static_cast<std::ptrdiff_t>(at),
                               std::move(moved));
      return GestureEdit{MoveKeyframe{at, oldTime}};
    }
    Result<GestureEdit> operator()(const ShiftKeyframes& e) const {
      if (e.from >= gesture.keyframes.size()) return badIndex(e.from, gesture);
      if (!std::isfinite(e.delta)) return Error{"shift: delta must be a number of seconds"};
      const double shifted = gesture.keyframes[e.from].time + e.delta;
      if (shifted < 0.0)
        return Error{"shift: " + keyName(e.from, gesture.keyframes[e.from].time) +
                     " would start before 0 s"};
      if (e.from > 0 && !(shifted > gesture.keyframes[e.from - 1].time)) {
        return Error{"shift: " + keyName(e.from, gesture.keyframes[e.from].time) +
                     " would not come after " +
                     keyName(e.from - 1, gesture.keyframes[e.from - 1].time)};
      }
      for (std::size_t i = e.from; i < gesture.keyframes.size(); ++i)
        gesture.keyframes[i].time += e.delta;
      return GestureEdit{ShiftKeyframes{e.from, -e.delta}};
    }
    Result<GestureEdit> operator()(const ScaleTime& e) const {
      if (!(e.factor > 0.0) || !std::isfinite(e.factor)) return Error{"scale: factor must be > 0"};
      for (Keyframe& keyframe : gesture.keyframes) keyframe.time *= e.factor;
      return GestureEdit{ScaleTime{1.0 / e.factor}};
    }
  };
  return std::visit(Visitor{gesture}, edit);
}

std::vector<Frame> playbackFrames(const Gesture& gesture, double framesPerSecond) {
  std::vector<Frame> frames;
  if (gesture.keyframes.empty() || !(framesPerSecond > 0.0)) return frames;
  // A tiny tolerance keeps a keyframe exactly on a frame boundary (1.5 s at 24 fps = frame 36) in
  // that frame despite rounding.
  constexpr double kEpsilon = 1e-9;
  auto frameOf = [&](double time) {
    return static_cast<std::size_t>(std::floor(time * framesPerSecond + kEpsilon));
  };
  const std::size_t count = frameOf(gesture.endTime()) + 1;
  frames.resize(count);
  for (std::size_t i = 0; i < count; ++i)
    frames[i] = {i, static_cast<double>(i) / framesPerSecond, -1};
  for (std::size_t k = gesture.keyframes.size(); k-- > 0;) {
    Frame& frame = frames[frameOf(gesture.keyframes[k].time)];
    frame.keyframe = static_cast<int>(k);  // going backwards, the first keyframe in a frame wins
    frame.time = gesture.keyframes[k].time;
  }
  return frames;
}

Result<GestureEdit> promoteInBetween(Gesture& gesture, double time, const Posture& posture) {
  if (!gesture.keyframes.empty() && (time < gesture.startTime() || time > gesture.endTime())) {
    return Error{"promote: " + seconds(time) + " is outside the gesture (" +
                 seconds(gesture.startTime()) + " to " + seconds(gesture.endTime()) + ")"};
  }
  if (hasTime(gesture, time)) return Error{"promote: " + seconds(time) + " is already a keyframe"};
  return applyEdit(gesture, InsertKeyframe{{time, posture}});
}

Result<Gesture> gestureFromJson(const Json& document, const GestureJsonOptions& options) {
  const std::string& prefix = options.pathPrefix;
  std::string problems;
  if (!document.is_object()) return Error{prefix + "(document): expected a gesture object"};
  Gesture gesture;
  gesture.keyframes.clear();
  bool sawKeyframes = false;
  for (auto it = document.begin(); it != document.end(); ++it) {
    const std::string& key = it.key();
    const Json& value = it.value();
    if (key == "format") {
      if (!value.is_string() || value.get<std::string>() != kGestureFormat) {
        appendProblem(problems, prefix + "format: " + value.dump() +
                                    " is not supported (expected \"" + std::string(kGestureFormat) +
                                    "\")");
      }
    } else if (key == "name") {
      if (!value.is_string())
        appendProblem(problems, prefix + "name: expected a string");
      else
        gesture.name = value.get<std::string>();
    } else if (key == "interpolation") {
      if (value == "smooth")
        gesture.interpolation = Interpolation::Smooth;
      else if (value == "linear")
        gesture.interpolation = Interpolation::Linear;
      else
        appendProblem(problems,
                      prefix + "interpolation: " + value.dump() + " is not smooth or linear");
    } else if (key == "keyframes") {
      sawKeyframes = true;
      if (!value.is_array()) {
        appendProblem(problems, prefix + "keyframes: expected an array");
        continue;
      }
      for (std::size_t i = 0; i < value.size(); ++i) {
        const std::string path = prefix + "keyframes[" + std::to_string(i) + "]";
        const Json& entry = value[i];
        if (!entry.is_object()) {
          appendProblem(problems, path + ": expected an object with time and posture");
          continue;
        }
        bool ok = true;
        for (auto field = entry.begin(); field != entry.end(); ++field) {
          if (field.key() != "time" && field.key() != "posture" && field.key() != "use") {
            appendProblem(problems, path + "." + field.key() + ": unknown field");
            ok = false;
          }
        }
        if (!entry.contains("time") || !entry["time"].is_number() ||
            !validTime(entry["time"].get<double>())) {
          appendProblem(problems, path + ".time: expected a number of seconds " + timeRange());
          ok = false;
        }
        auto spec = readPostureSpec(entry, path, problems);
        if (!spec || !ok) continue;
        auto posture = resolvePosture(*spec, options.resolver, path);
        if (!posture) {
          appendProblem(problems, posture.error().message);
          continue;
        }
        gesture.keyframes.push_back({entry["time"].get<double>(), std::move(posture).value()});
      }
    } else if (key == "note" || key == "source" || key == "approximation" || key == "id") {
      gesture.metadata[key] = value;
    } else {
      appendProblem(problems, prefix + key + ": unknown field");
    }
  }
  if (options.requireFormat && !document.contains("format")) {
    appendProblem(problems,
                  prefix + "format: missing (expected \"" + std::string(kGestureFormat) + "\")");
  }
  if (!sawKeyframes) appendProblem(problems, prefix + "keyframes: missing");
  if (problems.empty()) {
    if (Status valid = validateGesture(gesture); !valid) {
      std::string message = valid.error().message;
      // Prefix each line.
      std::string prefixed;
      std::size_t start = 0;
      while (start <= message.size()) {
        const auto end = message.find('\n', start);
        appendProblem(prefixed,
                      prefix + message.substr(start, end == std::string::npos ? std::string::npos
                                                                              : end - start));
        if (end == std::string::npos) break;
        start = end + 1;
      }
      problems = prefixed;
    }
  }
  if (!problems.empty()) return Error{problems};
  return gesture;
}

Result<Gesture> parseGesture(std::string_view text, const GestureJsonOptions& options) {
  std::string notJson;
  JsonProblems problems(notJson, options.pathPrefix);
  const auto document = parseJsonDocument<Json>(text, problems);
  if (!document) return Error{notJson};
  return gestureFromJson(*document, options);
}

Json gestureToJson(const Gesture& gesture, bool includeFormat) {
  Json document = Json::object();
  if (includeFormat) document["format"] = kGestureFormat;
  if (!gesture.name.empty()) document["name"] = gesture.name;
  document["interpolation"] = gesture.interpolation == Interpolation::Linear ? "linear" : "smooth";
  Json keyframes = Json::array();
  PostureWriteOptions options;
  options.includeFormat = false;
  options.includeComputed = false;
  options.onlyNonDefault = true;
  for (const Keyframe& keyframe : gesture.keyframes) {
    keyframes.push_back(
        {{"time", keyframe.time}, {"posture", postureToJson(keyframe.posture, options)}});
  }
  document["keyframes"] = std::move(keyframes);
  for (auto it = gesture.metadata.begin(); it != gesture.metadata.end(); ++it)
    document[it.key()] = it.value();
  return document;
}

}  // namespace signwright
