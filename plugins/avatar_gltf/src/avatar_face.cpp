#include "avatar_face.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

#include "signwright/kernel/facial_features.hpp"

namespace signwright::avatar {

std::string_view embeddedFaceMap();  // data/face_map.json, embedded by CMakeLists.txt

namespace {

using json = nlohmann::json;

constexpr std::array<std::string_view, 21> kChannels{
    "anger",         "disgust",         "fear",           "happiness",         "sadness",
    "surprise",      "browRaisedRight", "browRaisedLeft", "browFurrowedRight", "browFurrowedLeft",
    "lidWideRight",  "lidWideLeft",     "lidSquintRight", "lidSquintLeft",     "lidClosedRight",
    "lidClosedLeft", "lipsRounded",     "lipsStretched",  "lipsPressed",       "mouthOpen",
    "cheeksPuffed"};
constexpr std::size_t kFirstEyeChannel = 6;     // browRaisedRight
constexpr std::size_t kFirstMouthChannel = 16;  // lipsRounded

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// A morph target's name answers to `wanted` without regard to case, and so does its part after
// the last '.' ("blendShape1.jawOpen").
bool answersTo(std::string_view name, const std::string& wanted) {
  if (lower(name) == wanted) return true;
  const std::size_t dot = name.rfind('.');
  return dot != std::string_view::npos && lower(name.substr(dot + 1)) == wanted;
}

const json* member(const json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  const auto found = object.find(key);
  return found == object.end() ? nullptr : &*found;
}

float number(const json& object, const char* key, float fallback) {
  const json* value = member(object, key);
  return value && value->is_number() ? value->get<float>() : fallback;
}

// The name the scene reader gives a glTF mesh's morph target `index`.
std::string morphTargetName(const json& document, std::size_t mesh, std::size_t index) {
  const json* meshes = member(document, "meshes");
  if (meshes && meshes->is_array() && mesh < meshes->size()) {
    const json* extras = member((*meshes)[mesh], "extras");
    const json* names = extras ? member(*extras, "targetNames") : nullptr;
    if (names && names->is_array() && index < names->size() && (*names)[index].is_string() &&
        !(*names)[index].get<std::string>().empty()) {
      return (*names)[index].get<std::string>();
    }
  }
  return "target" + std::to_string(index);
}

std::size_t targetCount(const json& document, std::size_t mesh) {
  const json* meshes = member(document, "meshes");
  if (!meshes || !meshes->is_array() || mesh >= meshes->size()) return 0;
  const json* primitives = member((*meshes)[mesh], "primitives");
  std::size_t count = 0;
  if (primitives && primitives->is_array()) {
    for (const json& primitive : *primitives) {
      const json* targets = member(primitive, "targets");
      if (targets && targets->is_array()) count = std::max(count, targets->size());
    }
  }
  return count;
}

// How a VRM version spells its lookAt.
struct LookAtKeys {
  const char* path;  // of the type, for errors
  const char* type;
  const char* bone;
  const char* expression;
  const char* in;
  const char* out;
  std::array<const char*, 4> ranges;  // horizontal inner, outer, vertical down, up
};

// VRM 1.0 `lookAt` and VRM 0.x `firstPerson`.
constexpr LookAtKeys kVrm1LookAt{"VRMC_vrm.lookAt.type",
                                 "type",
                                 "bone",
                                 "expression",
                                 "inputMaxValue",
                                 "outputScale",
                                 {"rangeMapHorizontalInner", "rangeMapHorizontalOuter",
                                  "rangeMapVerticalDown", "rangeMapVerticalUp"}};
constexpr LookAtKeys kVrm0LookAt{
    "VRM.firstPerson.lookAtTypeName",
    "lookAtTypeName",
    "Bone",
    "BlendShape",
    "xRange",
    "yRange",
    {"lookAtHorizontalInner", "lookAtHorizontalOuter", "lookAtVerticalDown", "lookAtVerticalUp"}};

// A lookAt; missing range map numbers are 90 degrees in and 10 degrees (bone) or 1 out.
Result<LookAt> readLookAt(const json& object, const LookAtKeys& keys) {
  const std::string type = object.value(keys.type, std::string(keys.bone));
  if (type != keys.bone && type != keys.expression) {
    return Error{std::string(keys.path) + ": '" + keys.bone + "' or '" + keys.expression +
                 "' is required"};
  }
  LookAt lookAt;
  lookAt.kind = type == keys.bone ? LookAtKind::Bone : LookAtKind::Expression;
  const float scale = lookAt.kind == LookAtKind::Bone ? 10.0f : 1.0f;
  RangeMap* ranges[4] = {&lookAt.horizontalInner, &lookAt.horizontalOuter, &lookAt.verticalDown,
                         &lookAt.verticalUp};
  for (std::size_t r = 0; r < 4; ++r) {
    const json* given = member(object, keys.ranges[r]);
    *ranges[r] = given ? RangeMap{number(*given, keys.in, 90.0f), number(*given, keys.out, scale)}
                       : RangeMap{90.0f, scale};
  }
  return lookAt;
}

}  // namespace

std::span<const std::string_view> faceChannelNames() {
  return kChannels;
}

void faceChannelWeights(const Posture& posture, std::span<float> weights) {
  std::fill(weights.begin(), weights.end(), 0.0f);
  const std::int64_t facial = posture[Field::head_facialID];
  if (facial >= 1 && facial <= 6) {
    weights[static_cast<std::size_t>(facial - 1)] =
        std::clamp(posture[Dof::head_facialDegree], 0.0f, 1.2f);
  }
  const std::int64_t eyes[2] = {posture[Field::head_rEyeID], posture[Field::head_lEyeID]};
  for (std::size_t eye = 0; eye < 2; ++eye) {
    const std::optional<EyeFeature> feature = decodeEyeFeature(eyes[eye]);
    if (!feature) continue;
    auto set = [&](std::size_t pair) { weights[kFirstEyeChannel + 2 * pair + eye] = 1.0f; };
    if (feature->brow == Brow::Raised) set(0);
    if (feature->brow == Brow::Furrowed) set(1);
    if (feature->lid == Lid::Wide) set(2);
    if (feature->lid == Lid::Squint) set(3);
    if (feature->lid == Lid::Closed) set(4);
  }
  if (const std::optional<MouthFeature> mouth = decodeMouthFeature(posture[Field::head_mouthID])) {
    if (mouth->lips != Lips::Neutral)
      weights[kFirstMouthChannel + static_cast<std::size_t>(mouth->lips) - 1] = 1.0f;
    if (mouth->opening == MouthOpening::Half) weights[kFirstMouthChannel + 3] = 0.5f;
    if (mouth->opening == MouthOpening::Wide) weights[kFirstMouthChannel + 3] = 1.0f;
    if (mouth->cheeks == Cheeks::Puffed) weights[kFirstMouthChannel + 4] = 1.0f;
  }
}

Result<FaceMap> parseFaceMap(std::string_view text) {
  const json document = json::parse(text, nullptr, false);
  if (document.is_discarded() || !document.is_object()) return Error{"face map: not a JSON object"};
  if (document.value("format", std::string()) != "signwright.avatar-face-map/1")
    return Error{"face map.format: expected 'signwright.avatar-face-map/1'"};
  const json* sources = member(document, "sources");
  const json* channels = member(document, "channels");
  if (!sources || !sources->is_object()) return Error{"face map.sources: an object is required"};
  if (!channels || !channels->is_object()) return Error{"face map.channels: an object is required"};
  FaceMap map;
  map.channels.resize(kChannels.size());
  for (const auto& [name, alternatives] : channels->items()) {
    const auto known = std::find(kChannels.begin(), kChannels.end(), name);
    const std::string path = "face map.channels." + name;
    if (known == kChannels.end()) return Error{path + ": not a facial feature channel"};
    if (!alternatives.is_array()) return Error{path + ": an array of alternatives is required"};
    auto& out = map.channels[static_cast<std::size_t>(known - kChannels.begin())];
    for (std::size_t a = 0; a < alternatives.size(); ++a) {
      const json& alternative = alternatives[a];
      const std::string at = path + "[" + std::to_string(a) + "]";
      FaceMapAlternative parsed;
      const json* source = member(alternative, "source");
      if (!source || !source->is_string() || !sources->contains(source->get<std::string>()))
        return Error{at + ".source: one of the file's sources is required"};
      parsed.source = source->get<std::string>();
      const json* expression = member(alternative, "expression");
      const json* targets = member(alternative, "targets");
      if ((expression != nullptr) == (targets != nullptr))
        return Error{at + ": either 'expression' or 'targets' is required"};
      if (expression) {
        if (!expression->is_string() || expression->get<std::string>().empty())
          return Error{at + ".expression: a name is required"};
        parsed.expression = expression->get<std::string>();
      } else {
        if (!targets->is_object() || targets->empty())
          return Error{at + ".targets: an object of names and weights is required"};
        for (const auto& [target, weight] : targets->items()) {
          if (!weight.is_number() || !(weight.get<float>() > 0.0f) || weight.get<float>() > 1.0f)
            return Error{at + ".targets." + target + ": a weight in (0, 1] is required"};
          parsed.names.emplace_back(target, weight.get<float>());
        }
      }
      out.push_back(std::move(parsed));
    }
  }
  for (std::size_t c = 0; c < kChannels.size(); ++c) {
    if (map.channels[c].empty())
      return Error{"face map.channels." + std::string(kChannels[c]) + ": missing"};
  }
  if (const json* presets = member(document, "vrm0Presets"); presets && presets->is_object()) {
    for (const auto& [from, to] : presets->items()) {
      if (!to.is_string()) return Error{"face map.vrm0Presets." + from + ": a name is required"};
      map.vrm0Presets.emplace_back(from, to.get<std::string>());
    }
  }
  return map;
}

const FaceMap& defaultFaceMap() {
  static const FaceMap map = [] {
    auto parsed = parseFaceMap(embeddedFaceMap());
    return parsed.ok() ? std::move(parsed).value() : FaceMap{};
  }();
  return map;
}

float RangeMap::map(float degrees) const {
  if (!(inputMax > 0.0f)) return 0.0f;
  return outputScale * std::clamp(degrees, 0.0f, inputMax) / inputMax;
}

Result<AvatarFace> AvatarFace::read(const json& document, std::span<const std::string> morphNames,
                                    const FaceMap& map) {
  if (map.channels.size() != kChannels.size()) return Error{"the face map could not be read"};
  AvatarFace face;
  const json* extensions = member(document, "extensions");
  const json* vrm1 = extensions ? member(*extensions, "VRMC_vrm") : nullptr;
  const json* vrm0 = extensions && !vrm1 ? member(*extensions, "VRM") : nullptr;
  const json* nodes = member(document, "nodes");

  auto morphIndex = [&](const std::string& name) -> std::optional<std::size_t> {
    const auto found = std::find(morphNames.begin(), morphNames.end(), name);
    if (found == morphNames.end()) return std::nullopt;
    return static_cast<std::size_t>(found - morphNames.begin());
  };
  auto readOverride = [](const json& expression, const char* key) {
    const json* value = member(expression, key);
    if (value && value->is_string() && *value == "block") return Override::Block;
    if (value && value->is_string() && *value == "blend") return Override::Blend;
    return Override::None;
  };
  // A bind of glTF mesh `mesh`'s target `index` (weight 0..1); a target the scene did not read
  // (no POSITION deltas) moves nothing.
  auto bind = [&](Expression& out, std::size_t mesh, const json& index, float weight,
                  const std::string& at) -> Status {
    if (!index.is_number_integer() || index.get<std::int64_t>() < 0 ||
        static_cast<std::size_t>(index.get<std::int64_t>()) >= targetCount(document, mesh)) {
      return Error{at + ".index: not a morph target of mesh " + std::to_string(mesh)};
    }
    const auto target = static_cast<std::size_t>(index.get<std::int64_t>());
    if (auto m = morphIndex(morphTargetName(document, mesh, target)))
      out.binds.emplace_back(*m, std::clamp(weight, 0.0f, 1.0f));
    return {};
  };

  // An expression's binds: `meshOf` finds each bind's glTF mesh, `full` is the weight of 1.
  auto readBinds = [&](Expression& out, const json& object, const char* key, const std::string& at,
                       const auto& meshOf, float full) -> Status {
    const json* binds = member(object, key);
    if (!binds) return {};
    if (!binds->is_array()) return Error{at + "." + key + ": an array is required"};
    for (std::size_t b = 0; b < binds->size(); ++b) {
      const json& entry = (*binds)[b];
      const std::string bindAt = at + "." + key + "[" + std::to_string(b) + "]";
      const json* index = member(entry, "index");
      auto mesh = meshOf(entry, bindAt);
      if (!mesh.ok()) return mesh.error();
      if (!index) return Error{bindAt + ": an index is required"};
      if (Status bound = bind(out, *mesh, *index, number(entry, "weight", full) / full, bindAt);
          !bound.ok()) {
        return bound;
      }
    }
    return {};
  };

  if (vrm1) {
    const json* expressions = member(*vrm1, "expressions");
    for (const char* group : {"preset", "custom"}) {
      const json* named = expressions ? member(*expressions, group) : nullptr;
      if (!named) continue;
      if (!named->is_object())
        return Error{std::string("VRMC_vrm.expressions.") + group + ": an object is required"};
      for (const auto& [name, expression] : named->items()) {
        const std::string at = std::string("VRMC_vrm.expressions.") + group + "." + name;
        if (!expression.is_object()) return Error{at + ": an object is required"};
        Expression out;
        out.name = name;
        out.binary = expression.value("isBinary", false);
        out.blink = readOverride(expression, "overrideBlink");
        out.lookAt = readOverride(expression, "overrideLookAt");
        out.mouth = readOverride(expression, "overrideMouth");
        // VRM 1.0 binds name nodes, weighed 0..1.
        auto meshOf = [&](const json& entry, const std::string& bindAt) -> Result<std::size_t> {
          const json* node = member(entry, "node");
          if (!node || !node->is_number_integer() || !nodes || !nodes->is_array() ||
              node->get<std::int64_t>() < 0 ||
              static_cast<std::size_t>(node->get<std::int64_t>()) >= nodes->size()) {
            return Error{bindAt + ": a node of the file and an index are required"};
          }
          const json* mesh = member((*nodes)[node->get<std::size_t>()], "mesh");
          if (!mesh || !mesh->is_number_integer() || mesh->get<std::int64_t>() < 0)
            return Error{bindAt + ".node: node " + std::to_string(node->get<std::int64_t>()) +
                         " has no mesh"};
          return mesh->get<std::size_t>();
        };
        if (Status read = readBinds(out, expression, "morphTargetBinds", at, meshOf, 1.0f);
            !read.ok()) {
          return read.error();
        }
        face.expressions_.push_back(std::move(out));
      }
    }
    if (const json* lookAt = member(*vrm1, "lookAt")) {
      auto read = readLookAt(*lookAt, kVrm1LookAt);
      if (!read.ok()) return read.error();
      face.lookAt_ = *read;
    }
  } else if (vrm0) {
    const json* master = member(*vrm0, "blendShapeMaster");
    const json* groups = master ? member(*master, "blendShapeGroups") : nullptr;
    if (groups && !groups->is_array())
      return Error{"VRM.blendShapeMaster.blendShapeGroups: an array is required"};
    for (std::size_t g = 0; groups && g < groups->size(); ++g) {
      const json& group = (*groups)[g];
      const std::string at = "VRM.blendShapeMaster.blendShapeGroups[" + std::to_string(g) + "]";
      if (!group.is_object()) return Error{at + ": an object is required"};
      Expression out;
      const std::string preset = lower(group.value("presetName", std::string()));
      for (const auto& [from, to] : map.vrm0Presets) {
        if (from == preset) out.name = to;
      }
      if (out.name.empty()) out.name = group.value("name", std::string());
      out.binary = group.value("isBinary", false);
      // VRM 0.x binds name meshes, weighed in percent.
      auto meshOf = [](const json& entry, const std::string& bindAt) -> Result<std::size_t> {
        const json* mesh = member(entry, "mesh");
        if (!mesh || !mesh->is_number_integer() || mesh->get<std::int64_t>() < 0)
          return Error{bindAt + ": a mesh of the file and an index are required"};
        return mesh->get<std::size_t>();
      };
      if (Status read = readBinds(out, group, "binds", at, meshOf, 100.0f); !read.ok())
        return read.error();
      if (!out.name.empty()) face.expressions_.push_back(std::move(out));
    }
    if (const json* firstPerson = member(*vrm0, "firstPerson")) {
      // Each range's curve is read as a straight line from (0, 0) to (xRange, yRange).
      auto read = readLookAt(*firstPerson, kVrm0LookAt);
      if (!read.ok()) return read.error();
      face.lookAt_ = *read;
    }
  }
  for (const Expression& expression : face.expressions_)
    face.expressionNames_.push_back(expression.name);

  auto expressionIndex = [&](const std::string& name, bool anyCase) -> std::optional<std::size_t> {
    for (std::size_t e = 0; e < face.expressions_.size(); ++e) {
      const std::string& have = face.expressions_[e].name;
      if (anyCase ? lower(have) == lower(name) : have == name) return e;
    }
    return std::nullopt;
  };
  const char* looks[4] = {"lookLeft", "lookRight", "lookUp", "lookDown"};
  for (std::size_t l = 0; l < 4; ++l) {
    if (auto e = expressionIndex(looks[l], false)) face.look_[l] = static_cast<int>(*e);
  }

  face.channels_.resize(kChannels.size());
  face.sources_.resize(kChannels.size());
  for (std::size_t c = 0; c < kChannels.size(); ++c) {
    for (const FaceMapAlternative& alternative : map.channels[c]) {
      std::vector<Drive> drives;
      bool complete = true;
      if (!alternative.expression.empty()) {
        const auto e = expressionIndex(alternative.expression, false);
        if (e) drives.push_back({true, *e, 1.0f});
        complete = e.has_value();
      }
      for (const auto& [name, weight] : alternative.names) {
        if (auto e = expressionIndex(name, true)) {
          drives.push_back({true, *e, weight});
          continue;
        }
        const std::string wanted = lower(name);
        const auto m =
            std::find_if(morphNames.begin(), morphNames.end(),
                         [&](const std::string& have) { return answersTo(have, wanted); });
        if (m == morphNames.end()) {
          complete = false;
          break;
        }
        drives.push_back({false, static_cast<std::size_t>(m - morphNames.begin()), weight});
      }
      if (complete && !drives.empty()) {
        face.channels_[c] = std::move(drives);
        face.sources_[c] = alternative.source;
        break;
      }
    }
    if (face.sources_[c].empty()) face.lacking_.emplace_back(kChannels[c]);
  }
  return face;
}

std::string AvatarFace::channelSource(std::string_view channel) const {
  const auto found = std::find(kChannels.begin(), kChannels.end(), channel);
  if (found == kChannels.end()) return "";
  return sources_[static_cast<std::size_t>(found - kChannels.begin())];
}

std::array<std::pair<float, float>, 2> AvatarFace::eyeAngles(const Posture& posture) const {
  const float turn = posture[Dof::head_gazeTurnA], raise = posture[Dof::head_gazeRaiseA];
  const float vertical =
      raise >= 0.0f ? lookAt_.verticalUp.map(raise) : -lookAt_.verticalDown.map(-raise);
  // Toward the signer's left is inward for the right eye and outward for the left one.
  const float right =
      turn >= 0.0f ? lookAt_.horizontalInner.map(turn) : -lookAt_.horizontalOuter.map(-turn);
  const float left =
      turn >= 0.0f ? lookAt_.horizontalOuter.map(turn) : -lookAt_.horizontalInner.map(-turn);
  return {std::pair{right, vertical}, std::pair{left, vertical}};
}

void AvatarFace::morphWeights(const Posture& posture, std::span<float> weights) const {
  std::fill(weights.begin(), weights.end(), 0.0f);
  std::array<float, kChannels.size()> channel{};
  faceChannelWeights(posture, channel);
  std::vector<float> expression(expressions_.size(), 0.0f);
  for (std::size_t c = 0; c < kChannels.size(); ++c) {
    if (channel[c] == 0.0f) continue;
    for (const Drive& drive : channels_[c]) {
      if (drive.expression) {
        expression[drive.index] += channel[c] * drive.weight;
      } else if (drive.index < weights.size()) {
        weights[drive.index] += channel[c] * drive.weight;
      }
    }
  }
  if (lookAt_.kind == LookAtKind::Expression) {
    const float turn = posture[Dof::head_gazeTurnA], raise = posture[Dof::head_gazeRaiseA];
    // An expression lookAt turns both eyes alike: the outward range for either side.
    const float amount[4] = {lookAt_.horizontalOuter.map(turn), lookAt_.horizontalOuter.map(-turn),
                             lookAt_.verticalUp.map(raise), lookAt_.verticalDown.map(-raise)};
    for (std::size_t l = 0; l < 4; ++l) {
      if (look_[l] >= 0) expression[static_cast<std::size_t>(look_[l])] += amount[l];
    }
  }
  auto inGroup = [](const std::string& name, std::initializer_list<std::string_view> group) {
    return std::find(group.begin(), group.end(), name) != group.end();
  };
  const std::initializer_list<std::string_view> blink{"blink", "blinkLeft", "blinkRight"};
  const std::initializer_list<std::string_view> look{"lookUp", "lookDown", "lookLeft", "lookRight"};
  const std::initializer_list<std::string_view> mouth{"aa", "ih", "ou", "ee", "oh"};
  float keepBlink = 1.0f, keepLook = 1.0f, keepMouth = 1.0f;
  for (std::size_t e = 0; e < expressions_.size(); ++e) {
    float& w = expression[e];
    w = std::clamp(w, 0.0f, 1.0f);
    if (expressions_[e].binary) w = w > 0.5f ? 1.0f : 0.0f;
    if (w == 0.0f) continue;
    auto keep = [&](Override how, float& factor, std::initializer_list<std::string_view> group) {
      if (how == Override::None || inGroup(expressions_[e].name, group)) return;
      factor *= how == Override::Block ? 0.0f : 1.0f - w;
    };
    keep(expressions_[e].blink, keepBlink, blink);
    keep(expressions_[e].lookAt, keepLook, look);
    keep(expressions_[e].mouth, keepMouth, mouth);
  }
  for (std::size_t e = 0; e < expressions_.size(); ++e) {
    float w = expression[e];
    const std::string& name = expressions_[e].name;
    if (inGroup(name, blink)) w *= keepBlink;
    if (inGroup(name, look)) w *= keepLook;
    if (inGroup(name, mouth)) w *= keepMouth;
    for (const auto& [morph, amount] : expressions_[e].binds) {
      if (morph < weights.size()) weights[morph] += w * amount;
    }
  }
  for (float& w : weights) w = std::clamp(w, 0.0f, 1.0f);
}

}  // namespace signwright::avatar
