#include "signwright/kernel/posture_reference.hpp"

#include "signwright/kernel/json_reader.hpp"
#include "signwright/kernel/number_format.hpp"
#include "signwright/kernel/posture_json.hpp"

namespace signwright {

using Json = nlohmann::ordered_json;

void PostureOverrides::applyTo(Posture& posture) const {
  for (const auto& [dof, value] : dofs) posture[dof] = value;
  for (const auto& [field, value] : fields) posture[field] = value;
  posture.computed.valid = false;
}

PostureOverrides readOverrides(const Json& object, const std::string& path, std::string& problems) {
  PostureOverrides overrides;
  if (!object.is_object()) {
    appendProblem(problems, path + ": expected an object of {\"DOF path\": value}");
    return overrides;
  }
  JsonProblems found(problems);
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string where = path + "." + it.key();
    if (const auto dof = parseDofPath(it.key())) {
      if (const auto value = readDofValue(it.value(), *dof, where, found))
        overrides.dofs.emplace_back(*dof, *value);
    } else if (const auto field = findField(it.key())) {
      const FieldInfo& info = fieldInfo(*field);
      if (const auto value = readJsonInteger(it.value(), where, found, info.min, info.max))
        overrides.fields.emplace_back(*field, *value);
    } else {
      found.add(where, "unknown DOF or field");
    }
  }
  return overrides;
}

Json overridesToJson(const PostureOverrides& overrides) {
  Json object = Json::object();
  for (const auto& [dof, value] : overrides.dofs)
    object[dofDisplayPath(dof)] = shortestDouble(value);
  for (const auto& [field, value] : overrides.fields)
    object[std::string(fieldInfo(field).path)] = value;
  return object;
}

std::optional<PostureSpec> readPostureSpec(const Json& object, const std::string& path,
                                           std::string& problems) {
  const bool hasInline = object.contains("posture");
  const bool hasUse = object.contains("use");
  if (hasInline == hasUse) {
    appendProblem(problems,
                  path + ": needs either \"posture\" (inline) or \"use\" (lexicon names)");
    return std::nullopt;
  }
  PostureSpec spec;
  if (hasInline) {
    PostureJsonOptions options;
    options.requireFormat = false;
    options.pathPrefix = path + ".posture.";
    auto posture = postureFromJson(object["posture"], options);
    if (!posture) {
      appendProblem(problems, posture.error().message);
      return std::nullopt;
    }
    spec.inlinePosture = std::move(posture).value();
    return spec;
  }
  const Json& use = object["use"];
  const std::string usePath = path + ".use";
  if (!use.is_object()) {
    appendProblem(problems, usePath + ": expected an object");
    return std::nullopt;
  }
  const std::size_t before = problems.size();
  for (auto it = use.begin(); it != use.end(); ++it) {
    const std::string& key = it.key();
    std::string* target = key == "posture"      ? &spec.postureName
                          : key == "rHandShape" ? &spec.rHandShape
                          : key == "lHandShape" ? &spec.lHandShape
                          : key == "facial"     ? &spec.facial
                                                : nullptr;
    if (target != nullptr) {
      if (!it.value().is_string() || it.value().get<std::string>().empty()) {
        appendProblem(problems, usePath + "." + key + ": expected a name");
      } else {
        *target = it.value().get<std::string>();
      }
    } else if (key == "set") {
      spec.set = readOverrides(it.value(), usePath + ".set", problems);
    } else {
      appendProblem(problems,
                    usePath + "." + key +
                        ": unknown field (expected posture, rHandShape, lHandShape, facial, set)");
    }
  }
  if (problems.size() != before) return std::nullopt;
  return spec;
}

Json postureSpecToJson(const PostureSpec& spec) {
  if (spec.inlinePosture) {
    PostureWriteOptions options;
    options.includeFormat = false;
    options.includeComputed = false;
    options.onlyNonDefault = true;
    return Json{{"posture", postureToJson(*spec.inlinePosture, options)}};
  }
  Json use = Json::object();
  if (!spec.postureName.empty()) use["posture"] = spec.postureName;
  if (!spec.rHandShape.empty()) use["rHandShape"] = spec.rHandShape;
  if (!spec.lHandShape.empty()) use["lHandShape"] = spec.lHandShape;
  if (!spec.facial.empty()) use["facial"] = spec.facial;
  if (!spec.set.empty()) use["set"] = overridesToJson(spec.set);
  return Json{{"use", use}};
}

Result<Posture> resolvePosture(const PostureSpec& spec, const LexiconResolver* resolver,
                               const std::string& path) {
  if (spec.inlinePosture) return *spec.inlinePosture;
  const bool needsResolver = !spec.postureName.empty() || !spec.rHandShape.empty() ||
                             !spec.lHandShape.empty() || !spec.facial.empty();
  if (needsResolver && resolver == nullptr)
    return Error{path + ".use: names need a lexicon to resolve them"};
  std::string problems;
  Posture posture = Posture::neutral();
  if (!spec.postureName.empty()) {
    if (auto found = resolver->posture(spec.postureName)) {
      posture = *found;
    } else {
      appendProblem(problems, path + ".use.posture: no posture named \"" + spec.postureName + "\"");
    }
  }
  for (Side side : {Side::Right, Side::Left}) {
    const std::string& name = side == Side::Right ? spec.rHandShape : spec.lHandShape;
    if (name.empty()) continue;
    if (auto shape = resolver->handConfiguration(name)) {
      applyHandConfiguration(posture, side, *shape);
      posture.thumbContacts[sideIndex(side)] = resolver->handContacts(name);
    } else {
      appendProblem(problems, path + ".use." + std::string(sidePrefix(side)) +
                                  "HandShape: no hand configuration named \"" + name + "\"");
    }
  }
  if (!spec.facial.empty()) {
    if (auto facial = resolver->facialSignal(spec.facial)) {
      facial->applyTo(posture);
    } else {
      appendProblem(problems, path + ".use.facial: no facial signal named \"" + spec.facial + "\"");
    }
  }
  if (!problems.empty()) return Error{problems};
  spec.set.applyTo(posture);
  posture.computed.valid = false;
  return posture;
}

}  // namespace signwright
