#include "vrm_face.hpp"

#include <cmath>
#include <utility>

#include "signwright/kernel/dof.hpp"

namespace signwright::exporting::gltf {

using ordered_json = nlohmann::ordered_json;

namespace {

struct PresetPosture {
  const char* preset;
  std::int64_t facialId = 0;  // with head.facialDegree 1
  std::int64_t rightEye = 0;  // head.rEyeID
  std::int64_t leftEye = 0;   // head.lEyeID
  std::int64_t mouth = 0;     // head.mouthID
};

// The VRM 1.0 presets and the canonical features that show them (docs/conventions.md: eye codes
// 10 x brow + lid, lid 3 closed; mouth codes 100 x cheeks + 10 x opening + lips, lips 1 rounded,
// 2 stretched; opening 1 half, 2 wide). "relaxed" has no canonical feature and is not written.
constexpr PresetPosture kPresets[] = {
    {"happy", 4},        {"angry", 1},           {"sad", 5},           {"surprised", 6},
    {"blink", 0, 3, 3},  {"blinkLeft", 0, 0, 3}, {"blinkRight", 0, 3}, {"aa", 0, 0, 0, 20},
    {"ih", 0, 0, 0, 12}, {"ou", 0, 0, 0, 1},     {"ee", 0, 0, 0, 2},   {"oh", 0, 0, 0, 11},
};

}  // namespace

Result<ordered_json> vrmExpressions(const plugin::BodyModel& model,
                                    std::span<const MorphNode> nodes) {
  const std::size_t count = model.morphTargetNames().size();
  ordered_json presets = ordered_json::object();
  if (count == 0) return presets;
  std::vector<float> weights(count);
  for (const PresetPosture& wanted : kPresets) {
    Posture posture = Posture::neutral();
    posture[Field::head_facialID] = wanted.facialId;
    posture[Dof::head_facialDegree] = wanted.facialId ? 1.0f : 0.0f;
    posture[Field::head_rEyeID] = wanted.rightEye;
    posture[Field::head_lEyeID] = wanted.leftEye;
    posture[Field::head_mouthID] = wanted.mouth;
    if (Status weighed = model.morphWeights(posture, weights); !weighed.ok())
      return weighed.error();
    ordered_json binds = ordered_json::array();
    for (const MorphNode& node : nodes) {
      for (std::size_t t = 0; t < node.nameIndex.size(); ++t) {
        const std::size_t name = node.nameIndex[t];
        if (name >= count || !(weights[name] > 1e-4f)) continue;
        binds.push_back({{"node", node.node}, {"index", t}, {"weight", weights[name]}});
      }
    }
    if (binds.empty()) continue;
    presets[wanted.preset] = {{"morphTargetBinds", std::move(binds)}, {"isBinary", false}};
  }
  if (presets.empty()) return presets;
  return ordered_json{{"preset", std::move(presets)}};
}

ordered_json vrmLookAt(const plugin::BodySkeleton& skeleton, const ordered_json& bones) {
  for (const char* needed : {"head", "leftEye", "rightEye"}) {
    if (!bones.contains(needed)) return nullptr;
  }
  std::vector<int> parents;
  std::vector<plugin::JointTransform> local;
  for (const plugin::BodyJoint& joint : skeleton.joints) {
    parents.push_back(joint.parent);
    local.push_back(joint.rest);
  }
  std::vector<glm::mat4> world(skeleton.joints.size());
  plugin::worldMatrices(parents, local, world);
  auto at = [&](const char* bone) {
    return glm::vec3(world[bones[bone]["node"].get<std::size_t>()][3]);
  };
  // From the head bone to between the eyes, at rest.
  const glm::vec3 offset = 0.5f * (at("leftEye") + at("rightEye")) - at("head");
  const float turn = dofInfo(Dof::head_gazeTurnA).max, raise = dofInfo(Dof::head_gazeRaiseA).max;
  auto range = [](float degrees) {
    return ordered_json{{"inputMaxValue", degrees}, {"outputScale", degrees}};
  };
  return {{"offsetFromHeadBone", {offset.x, offset.y, offset.z}},
          {"type", "bone"},
          {"rangeMapHorizontalInner", range(turn)},
          {"rangeMapHorizontalOuter", range(turn)},
          {"rangeMapVerticalDown", range(-dofInfo(Dof::head_gazeRaiseA).min)},
          {"rangeMapVerticalUp", range(raise)}};
}

}  // namespace signwright::exporting::gltf
