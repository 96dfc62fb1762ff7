#pragma once
// Which joint of a file's skeleton stands for which canonical joint: the VRM humanoid bone map
// (VRMC_vrm 1.0, VRM 0.x), else bone names (Mixamo and Ready Player Me, Signwright's own, common
// rig names such as upper_arm.L or hand_l), then the hierarchy for the finger tips.

#include <array>
#include <string>
#include <vector>

#include "gltf_scene.hpp"
#include "signwright/avatar_gltf/gltf_avatar.hpp"
#include "signwright/kernel/canonical_body.hpp"

namespace signwright::avatar {

struct HumanoidMap {
  std::array<int, kCanonicalJointCount> joint{};  // canonical -> avatar joint, -1 when absent
  BoneMapSource source = BoneMapSource::Names;
};

// Fails when the skeleton is not a humanoid: no hips, head, upper arm, forearm or hand of a side.
Result<HumanoidMap> findHumanoid(const GltfScene& scene);

// What a humanoid lacks, for people: "neck", "left eye", "left thumb", "right hand's fingers" ...
std::vector<std::string> lackingParts(const HumanoidMap& map);

}  // namespace signwright::avatar
