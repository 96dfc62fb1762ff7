#include "signwright/kernel/sign_document.hpp"

#include <algorithm>
#include <cmath>

#include "signwright/kernel/json_reader.hpp"
#include "signwright/kernel/number_format.hpp"

namespace signwright {

using Json = nlohmann::ordered_json;

namespace {

constexpr SignPartKind kKinds[] = {
    SignPartKind::Hold, SignPartKind::Movement, SignPartKind::Part,  SignPartKind::Gesture,
    SignPartKind::Sign, SignPartKind::Insert,   SignPartKind::Modify};
constexpr const char* kRoles[] = {"handShape", "orientation", "location", "movement", "nonManual"};
// What a lexicon entry carries along besides the sign itself ('lexicon export' writes them).
constexpr const char* kMetadataKeys[] = {"notations", "keywords",      "related", "relatedSigns",
                                         "note",      "approximation", "id",      "source"};

std::string seconds(double time) {
  return formatFloat(static_cast<float>(time)) + " s";
}

bool readNumber(const Json& object, const char* key, const std::string& path, double& out,
                std::string& problems, bool required, double minimum = 0.0) {
  const auto it = object.find(key);
  if (it == object.end()) {
    if (required) appendProblem(problems, path + "." + key + ": missing");
    return false;
  }
  if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < minimum) {
    appendProblem(problems, path + "." + key + ": expected a number of seconds >= " +
                                formatFloat(static_cast<float>(minimum)));
    return false;
  }
  out = it->get<double>();
  return true;
}

std::vector<TimedPostureSpec> readKeyframes(const Json& part, const std::string& path,
                                            std::string& problems) {
  std::vector<TimedPostureSpec> keyframes;
  const auto it = part.find("keyframes");
  if (it == part.end() || !it->is_array() || it->empty()) {
    appendProblem(problems, path + ".keyframes: expected a non-empty array of {time, posture|use}");
    return keyframes;
  }
  for (std::size_t k = 0; k < it->size(); ++k) {
    const std::string where = path + ".keyframes[" + std::to_string(k) + "]";
    const Json& entry = (*it)[k];
    if (!entry.is_object()) {
      appendProblem(problems, where + ": expected an object");
      continue;
    }
    for (auto field = entry.begin(); field != entry.end(); ++field) {
      if (field.key() != "time" && field.key() != "posture" && field.key() != "use") {
        appendProblem(problems, where + "." + field.key() + ": unknown field");
      }
    }
    double time = 0.0;
    const bool timed = readNumber(entry, "time", where, time, problems, true);
    auto spec = readPostureSpec(entry, where, problems);
    if (timed && spec) {
      if (!keyframes.empty() && !(time > keyframes.back().time)) {
        appendProblem(problems, where + " (" + seconds(time) + ") must come after keyframes[" +
                                    std::to_string(k - 1) + "] (" + seconds(keyframes.back().time) +
                                    ")");
      }
      keyframes.push_back({time, std::move(*spec)});
    }
  }
  return keyframes;
}

bool knownKey(SignPartKind kind, const std::string& key) {
  if (key == "kind" || key == "label") return true;
  switch (kind) {
    case SignPartKind::Hold:
      return key == "duration" || key == "posture" || key == "use";
    case SignPartKind::Movement:
      return key == "keyframes";
    case SignPartKind::Part:
      return key == "keyframes" || key == "role";
    case SignPartKind::Gesture:
      return key == "ref" || key == "gesture" || key == "transition";
    case SignPartKind::Sign:
      return key == "ref" || key == "language" || key == "transition";
    case SignPartKind::Insert:
      return key == "time" || key == "posture" || key == "use";
    case SignPartKind::Modify:
      return key == "from" || key == "to" || key == "set" || key == "add";
  }
  return false;
}

}  // namespace

std::string_view signPartKindName(SignPartKind kind) {
  switch (kind) {
    case SignPartKind::Hold:
      return "hold";
    case SignPartKind::Movement:
      return "movement";
    case SignPartKind::Part:
      return "part";
    case SignPartKind::Gesture:
      return "gesture";
    case SignPartKind::Sign:
      return "sign";
    case SignPartKind::Insert:
      return "insert";
    case SignPartKind::Modify:
      return "modify";
  }
  return "?";
}

Result<SignDocument> signFromJson(const Json& document, const SignJsonOptions& options) {
  const std::string& prefix = options.pathPrefix;
  std::string problems;
  if (!document.is_object()) return Error{prefix + "(document): expected a sign object"};
  SignDocument sign;
  for (auto it = document.begin(); it != document.end(); ++it) {
    const std::string& key = it.key();
    const Json& value = it.value();
    if (key == "format") {
      if (!value.is_string() || value.get<std::string>() != kSignFormat) {
        appendProblem(problems, prefix + "format: " + value.dump() +
                                    " is not supported (expected \"" + std::string(kSignFormat) +
                                    "\")");
      }
    } else if (key == "gloss") {
      if (!value.is_string() || value.get<std::string>().empty())
        appendProblem(problems, prefix + "gloss: expected a non-empty string");
      else
        sign.gloss = value.get<std::string>();
    } else if (key == "language") {
      const std::string code = value.is_string() ? value.get<std::string>() : std::string();
      const bool iso = code.size() == 3 && std::all_of(code.begin(), code.end(),
                                                       [](char c) { return c >= 'a' && c <= 'z'; });
      if (!iso)
        appendProblem(problems, prefix + "language: expected an ISO 639-3 code such as \"ase\"");
      else
        sign.language = code;
    } else if (key == "allowsMetathesis") {
      if (!value.is_boolean())
        appendProblem(problems, prefix + "allowsMetathesis: expected true or false");
      else
        sign.allowsMetathesis = value.get<bool>();
    } else if (key == "parts") {
      if (!value.is_array()) {
        appendProblem(problems, prefix + "parts: expected an array");
        continue;
      }
      for (std::size_t i = 0; i < value.size(); ++i) {
        const std::string path = prefix + "parts[" + std::to_string(i) + "]";
        const Json& entry = value[i];
        if (!entry.is_object() || !entry.contains("kind") || !entry["kind"].is_string()) {
          appendProblem(problems, path + ": expected an object with a \"kind\"");
          continue;
        }
        SignPart part;
        const std::string kind = entry["kind"].get<std::string>();
        const auto found = std::find_if(std::begin(kKinds), std::end(kKinds), [&](SignPartKind k) {
          return signPartKindName(k) == kind;
        });
        if (found == std::end(kKinds)) {
          appendProblem(problems,
                        path + ".kind: \"" + kind +
                            "\" is not hold, movement, part, gesture, sign, insert or modify");
          continue;
        }
        part.kind = *found;
        const std::size_t before = problems.size();
        for (auto field = entry.begin(); field != entry.end(); ++field) {
          if (!knownKey(part.kind, field.key()))
            appendProblem(problems, path + "." + field.key() + ": unknown field for a " + kind);
        }
        if (entry.contains("label")) {
          if (!entry["label"].is_string())
            appendProblem(problems, path + ".label: expected a string");
          else
            part.label = entry["label"].get<std::string>();
        }
        switch (part.kind) {
          case SignPartKind::Hold: {
            readNumber(entry, "duration", path, part.duration, problems, true);
            if (!(part.duration > 0.0) && entry.contains("duration") &&
                entry["duration"].is_number()) {
              appendProblem(problems, path + ".duration: a hold lasts more than 0 s");
            }
            if (auto spec = readPostureSpec(entry, path, problems)) part.posture = std::move(*spec);
            break;
          }
          case SignPartKind::Movement:
            part.keyframes = readKeyframes(entry, path, problems);
            break;
          case SignPartKind::Part: {
            part.keyframes = readKeyframes(entry, path, problems);
            const auto role = entry.find("role");
            if (role == entry.end() || !role->is_string() ||
                std::none_of(std::begin(kRoles), std::end(kRoles),
                             [&](const char* r) { return *role == r; })) {
              appendProblem(
                  problems,
                  path + ".role: expected handShape, orientation, location, movement or nonManual");
            } else {
              part.role = role->get<std::string>();
            }
            break;
          }
          case SignPartKind::Gesture:
          case SignPartKind::Sign: {
            readNumber(entry, "transition", path, part.transition, problems, false, 0.01);
            if (part.kind == SignPartKind::Gesture && entry.contains("gesture")) {
              GestureJsonOptions gestureOptions;
              gestureOptions.requireFormat = false;
              gestureOptions.pathPrefix = path + ".gesture.";
              auto gesture = gestureFromJson(entry["gesture"], gestureOptions);
              if (!gesture)
                appendProblem(problems, gesture.error().message);
              else
                part.gesture = std::move(gesture).value();
            } else if (!entry.contains("ref") || !entry["ref"].is_string() ||
                       entry["ref"].get<std::string>().empty()) {
              appendProblem(problems,
                            path + ".ref: expected the " +
                                std::string(part.kind == SignPartKind::Sign ? "gloss of a sign"
                                                                            : "name of a gesture"));
            } else {
              part.ref = entry["ref"].get<std::string>();
            }
            if (entry.contains("language")) {
              if (!entry["language"].is_string() ||
                  entry["language"].get<std::string>().size() != 3) {
                appendProblem(problems, path + ".language: expected an ISO 639-3 code");
              } else {
                part.language = entry["language"].get<std::string>();
              }
            }
            break;
          }
          case SignPartKind::Insert:
            readNumber(entry, "time", path, part.time, problems, true);
            if (auto spec = readPostureSpec(entry, path, problems)) part.posture = std::move(*spec);
            break;
          case SignPartKind::Modify:
            readNumber(entry, "from", path, part.from, problems, true);
            readNumber(entry, "to", path, part.to, problems, true);
            if (part.to < part.from)
              appendProblem(problems, path + ": \"to\" comes before \"from\"");
            if (entry.contains("set"))
              part.set = readOverrides(entry["set"], path + ".set", problems);
            if (entry.contains("add")) {
              part.add = readOverrides(entry["add"], path + ".add", problems);
              if (!part.add.fields.empty())
                appendProblem(problems, path + ".add: integer fields can only be set");
            }
            if (part.set.empty() && part.add.empty() && problems.size() == before) {
              appendProblem(problems, path + ": a modify part needs \"set\" or \"add\"");
            }
            break;
        }
        if (problems.size() == before) sign.parts.push_back(std::move(part));
      }
    } else if (std::any_of(std::begin(kMetadataKeys), std::end(kMetadataKeys),
                           [&](const char* k) { return key == k; })) {
      sign.metadata[key] = value;
    } else {
      appendProblem(problems, prefix + key + ": unknown field");
    }
  }
  if (options.requireFormat && !document.contains("format")) {
    appendProblem(problems,
                  prefix + "format: missing (expected \"" + std::string(kSignFormat) + "\")");
  }
  if (sign.gloss.empty() && !document.contains("gloss"))
    appendProblem(problems, prefix + "gloss: missing");
  if (!document.contains("parts")) appendProblem(problems, prefix + "parts: missing");
  if (!problems.empty()) return Error{problems};
  return sign;
}

Result<SignDocument> parseSign(std::string_view text, const SignJsonOptions& options) {
  std::string notJson;
  JsonProblems problems(notJson, options.pathPrefix);
  const auto document = parseJsonDocument<Json>(text, problems);
  if (!document) return Error{notJson};
  return signFromJson(*document, options);
}

Json signToJson(const SignDocument& sign) {
  Json document = Json::object();
  document["format"] = kSignFormat;
  document["gloss"] = sign.gloss;
  if (!sign.language.empty()) document["language"] = sign.language;
  if (sign.allowsMetathesis) document["allowsMetathesis"] = true;
  Json parts = Json::array();
  for (const SignPart& part : sign.parts) {
    Json entry = Json::object();
    entry["kind"] = signPartKindName(part.kind);
    if (!part.label.empty()) entry["label"] = part.label;
    auto keyframes = [&part] {
      Json list = Json::array();
      for (const TimedPostureSpec& k : part.keyframes) {
        Json item = {{"time", k.time}};
        item.update(postureSpecToJson(k.posture));
        list.push_back(std::move(item));
      }
      return list;
    };
    switch (part.kind) {
      case SignPartKind::Hold:
        entry["duration"] = part.duration;
        entry.update(postureSpecToJson(part.posture));
        break;
      case SignPartKind::Movement:
        entry["keyframes"] = keyframes();
        break;
      case SignPartKind::Part:
        entry["role"] = part.role;
        entry["keyframes"] = keyframes();
        break;
      case SignPartKind::Gesture:
      case SignPartKind::Sign:
        if (part.gesture)
          entry["gesture"] = gestureToJson(*part.gesture, false);
        else
          entry["ref"] = part.ref;
        if (!part.language.empty()) entry["language"] = part.language;
        if (part.transition != 0.25) entry["transition"] = part.transition;
        break;
      case SignPartKind::Insert:
        entry["time"] = part.time;
        entry.update(postureSpecToJson(part.posture));
        break;
      case SignPartKind::Modify:
        entry["from"] = part.from;
        entry["to"] = part.to;
        if (!part.set.empty()) entry["set"] = overridesToJson(part.set);
        if (!part.add.empty()) entry["add"] = overridesToJson(part.add);
        break;
    }
    parts.push_back(std::move(entry));
  }
  document["parts"] = std::move(parts);
  for (auto it = sign.metadata.begin(); it != sign.metadata.end(); ++it)
    document[it.key()] = it.value();
  return document;
}

bool samePosture(const Posture& a, const Posture& b) {
  for (std::size_t d = 0; d < kDofCount; ++d) {
    if (std::abs(a.dofs[d] - b.dofs[d]) > 1e-3f) return false;
  }
  return a.fields == b.fields && a.thumbContacts == b.thumbContacts;
}

std::vector<Segment> movementHoldSegments(const std::vector<TimelineKey>& keys) {
  std::vector<Segment> segments;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    const SegmentType type = samePosture(keys[k].posture, keys[k + 1].posture)
                                 ? SegmentType::Hold
                                 : SegmentType::Movement;
    // A movement continues through its postures; a hold is one posture at two times (consecutive
    // equal pairs extend it).
    if (!segments.empty() && segments.back().type == type && segments.back().lastKey == k) {
      segments.back().lastKey = k + 1;
      segments.back().end = keys[k + 1].time;
    } else {
      segments.push_back({type, k, k + 1, keys[k].time, keys[k + 1].time});
    }
  }
  return segments;
}

Gesture SignTimeline::toGesture() const {
  Gesture gesture;
  gesture.name = gloss;
  for (const TimelineKey& key : keys) gesture.keyframes.push_back({key.time, key.posture});
  return gesture;
}

namespace {

class Flattener {
 public:
  Flattener(const LexiconResolver* resolver, const FlattenOptions& options)
      : resolver_(resolver), options_(options) {}

  // Appends the sign's keys to `keys` starting at `start` (or at 0 if empty), returns success.
  bool flatten(const SignDocument& sign, std::vector<TimelineKey>& keys,
               std::vector<PartSpan>& spans, const std::string& pathPrefix,
               const std::string& sourcePrefix, int depth) {
    if (depth > options_.maxDepth) {
      problem(pathPrefix + ": signs nested deeper than " + std::to_string(options_.maxDepth));
      return false;
    }
    if (stack_.empty())
      name_ = sign.gloss + (sign.language.empty() ? "" : " (" + sign.language + ")");
    stack_.push_back(sign.gloss + "/" + sign.language);
    const std::size_t firstOwnKey = keys.size();
    double end = keys.empty() ? 0.0 : keys.back().time;
    struct Deferred {
      const SignPart* part;
      std::string path;
    };
    std::vector<Deferred> inserts, modifies;
    for (std::size_t i = 0; i < sign.parts.size() && !tooLarge_; ++i) {
      if (!withinLimits(++partsMade_, options_.maxParts, "parts")) break;
      const SignPart& part = sign.parts[i];
      const std::string path = pathPrefix + "parts[" + std::to_string(i) + "]";
      const std::string what = path + " (" + std::string(signPartKindName(part.kind)) +
                               (part.label.empty() ? "" : " '" + part.label + "'") + ")";
      const std::string source = sourcePrefix + sign.gloss + " parts[" + std::to_string(i) + "] " +
                                 std::string(signPartKindName(part.kind)) +
                                 (part.label.empty() ? "" : " '" + part.label + "'");
      const double partStart = end;
      switch (part.kind) {
        case SignPartKind::Hold: {
          auto posture = resolvePosture(part.posture, resolver_, path);
          if (!posture) {
            problem(posture.error().message);
            break;
          }
          if (keys.empty()) {
            ++keysMade_;
            keys.push_back({end, *posture, source});
          } else if (!samePosture(keys.back().posture, *posture)) {
            problem(what +
                    ": holds a posture other than the one the previous part ended with; put a "
                    "movement before it");
            break;
          }
          end += part.duration;
          keys.push_back({end, std::move(posture).value(), source});
          withinLimits(++keysMade_, options_.maxKeys, "keyframes");
          break;
        }
        case SignPartKind::Movement:
        case SignPartKind::Part: {
          if (!keys.empty() && part.keyframes.front().time <= 0.0) {
            problem(what +
                    ".keyframes[0].time: a movement starts from the previous posture, so its first "
                    "keyframe comes after 0 s");
            break;
          }
          const Posture* previous = keys.empty() ? nullptr : &keys.back().posture;
          std::vector<TimelineKey> added;
          for (std::size_t k = 0; k < part.keyframes.size(); ++k) {
            auto posture = resolvePosture(part.keyframes[k].posture, resolver_,
                                          path + ".keyframes[" + std::to_string(k) + "]");
            if (!posture) {
              problem(posture.error().message);
              continue;
            }
            const Posture* before = added.empty() ? previous : &added.back().posture;
            if (part.kind == SignPartKind::Movement && before != nullptr &&
                samePosture(*before, *posture)) {
              problem(what + ".keyframes[" + std::to_string(k) +
                      "]: equals the posture before it; adjacent postures of a movement differ "
                      "(use a hold)");
            }
            added.push_back({end + part.keyframes[k].time, std::move(posture).value(), source});
          }
          if (!added.empty()) end = added.back().time;
          keys.insert(keys.end(), added.begin(), added.end());
          withinLimits(keysMade_ += added.size(), options_.maxKeys, "keyframes");
          break;
        }
        case SignPartKind::Gesture:
        case SignPartKind::Sign: {
          std::vector<TimelineKey> sub;
          std::vector<PartSpan> subSpans;
          if (part.kind == SignPartKind::Gesture) {
            std::optional<Gesture> gesture = part.gesture;
            if (!gesture) {
              if (resolver_ == nullptr) {
                problem(path + ".ref: gesture \"" + part.ref + "\" needs a lexicon to resolve it");
                break;
              }
              gesture = resolver_->gesture(part.ref);
              if (!gesture) {
                problem(path + ".ref: no gesture named \"" + part.ref + "\"");
                break;
              }
            }
            if (!withinLimits(keysMade_ += gesture->keyframes.size(), options_.maxKeys,
                              "keyframes"))
              break;
            for (const Keyframe& k : gesture->keyframes) sub.push_back({k.time, k.posture, source});
          } else {
            const std::string language = part.language.empty() ? sign.language : part.language;
            const std::string id = part.ref + "/" + language;
            if (std::find(stack_.begin(), stack_.end(), id) != stack_.end()) {
              problem(path + ".ref: sign " + part.ref + " includes itself");
              break;
            }
            if (resolver_ == nullptr) {
              problem(path + ".ref: sign " + part.ref + " needs a lexicon to resolve it");
              break;
            }
            auto nested = resolver_->sign(part.ref, language);
            if (!nested) {
              problem(path + ".ref: no sign " + part.ref + " in " +
                      (language.empty() ? "this lexicon" : language));
              break;
            }
            if (!flatten(*nested, sub, subSpans, path + " > ", sourcePrefix + sign.gloss + " > ",
                         depth + 1))
              break;
          }
          if (sub.empty()) break;
          const double subStart = sub.front().time;
          double offset = end - subStart;
          std::size_t skip = 0;
          if (!keys.empty()) {
            if (samePosture(keys.back().posture, sub.front().posture)) {
              skip = 1;  // continues where the previous part ended
            } else {
              offset += part.transition;  // a transition movement leads into the part
            }
          }
          for (std::size_t k = skip; k < sub.size(); ++k) {
            sub[k].time += offset;
            keys.push_back(std::move(sub[k]));
          }
          end = keys.back().time;
          if (!withinLimits(end - keys.front().time, options_.maxDuration)) break;
          spans.push_back(
              {path, part.kind, part.ref.empty() ? part.label : part.ref, partStart, end, depth});
          for (PartSpan& span : subSpans) {
            span.start += offset;
            span.end += offset;
            spans.push_back(std::move(span));
          }
          continue;
        }
        case SignPartKind::Insert:
          inserts.push_back({&part, path});
          continue;
        case SignPartKind::Modify:
          modifies.push_back({&part, path});
          continue;
      }
      if (!keys.empty() && !withinLimits(end - keys.front().time, options_.maxDuration)) break;
      spans.push_back(
          {path, part.kind, part.label.empty() ? part.role : part.label, partStart, end, depth});
    }
    if (tooLarge_) {
      stack_.pop_back();
      return false;
    }
    // Inserted postures, then modifications, relative to this sign's start.
    const double signStart = keys.size() > firstOwnKey ? keys[firstOwnKey].time : end;
    for (const Deferred& d : inserts) {
      const double time = signStart + d.part->time;
      if (keys.size() <= firstOwnKey || time <= keys[firstOwnKey].time ||
          time >= keys.back().time) {
        problem(d.path + ".time: " + seconds(d.part->time) + " is not inside the sign (0 to " +
                seconds(end - signStart) + ")");
        continue;
      }
      const auto at =
          std::upper_bound(keys.begin() + static_cast<std::ptrdiff_t>(firstOwnKey), keys.end(),
                           time, [](double t, const TimelineKey& k) { return t < k.time; });
      if ((at - 1)->time == time) {
        problem(d.path + ".time: a posture already sits at " + seconds(d.part->time));
        continue;
      }
      auto posture = resolvePosture(d.part->posture, resolver_, d.path);
      if (!posture) {
        problem(posture.error().message);
        continue;
      }
      if (!withinLimits(++keysMade_, options_.maxKeys, "keyframes")) break;
      keys.insert(at,
                  {time, std::move(posture).value(),
                   sourcePrefix + sign.gloss + " " + d.path.substr(pathPrefix.size()) + " insert"});
      spans.push_back({d.path, SignPartKind::Insert, d.part->label, time, time, depth});
    }
    for (const Deferred& d : modifies) {
      const double from = signStart + d.part->from, to = signStart + d.part->to;
      std::size_t touched = 0;
      for (std::size_t k = firstOwnKey; k < keys.size(); ++k) {
        if (keys[k].time < from - 1e-9 || keys[k].time > to + 1e-9) continue;
        Posture& posture = keys[k].posture;
        d.part->set.applyTo(posture);
        for (const auto& [dof, delta] : d.part->add.dofs) {
          const DofInfo& info = dofInfo(dof);
          posture[dof] = std::clamp(posture[dof] + delta, info.min, info.max);
        }
        ++touched;
      }
      if (touched == 0)
        problem(d.path + ": no posture of the sign lies between " + seconds(d.part->from) +
                " and " + seconds(d.part->to));
      spans.push_back({d.path, SignPartKind::Modify, d.part->label, from, to, depth});
    }
    stack_.pop_back();
    return problems_.empty();
  }

  void problem(const std::string& line) { appendProblem(problems_, line); }
  const std::string& problems() const { return problems_; }

 private:
  // Whether `made` (keyframes or parts so far, nested signs included) is within `limit`; the
  // first time it is not, the one problem of the whole sign, after which flattening stops.
  bool withinLimits(std::size_t made, std::size_t limit, const char* what) {
    if (made <= limit) return true;
    tooLarge(std::string("flattens to more than ") + std::to_string(limit) + " " + what);
    return false;
  }
  bool withinLimits(double duration, double limit) {
    if (duration <= limit) return true;
    tooLarge("lasts longer than " + seconds(limit));
    return false;
  }
  void tooLarge(const std::string& why) {
    if (tooLarge_) return;
    tooLarge_ = true;
    problems_.clear();
    problem("parts: the sign " + name_ + " " + why +
            " (the limit of a sign, nested signs included)");
  }

  std::size_t keysMade_ = 0, partsMade_ = 0;
  bool tooLarge_ = false;
  std::string name_;  // the sign flattened, for the problem of a sign too large
  const LexiconResolver* resolver_;
  FlattenOptions options_;
  std::vector<std::string> stack_;
  std::string problems_;
};

}  // namespace

Result<SignTimeline> flattenSign(const SignDocument& sign, const LexiconResolver* resolver,
                                 const FlattenOptions& options) {
  Flattener flattener(resolver, options);
  SignTimeline timeline;
  timeline.gloss = sign.gloss;
  timeline.language = sign.language;
  timeline.allowsMetathesis = sign.allowsMetathesis;
  flattener.flatten(sign, timeline.keys, timeline.parts, "", "", 0);
  if (!flattener.problems().empty()) return Error{flattener.problems()};
  if (timeline.keys.empty()) return Error{"parts: the sign " + sign.gloss + " has no postures"};
  // Start at 0.
  const double start = timeline.keys.front().time;
  if (start != 0.0) {
    for (TimelineKey& key : timeline.keys) key.time -= start;
    for (PartSpan& span : timeline.parts) {
      span.start -= start;
      span.end -= start;
    }
  }
  timeline.segments = movementHoldSegments(timeline.keys);
  return timeline;
}

}  // namespace signwright
