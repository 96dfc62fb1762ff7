#pragma once
// The skeleton a glTF file is written with: the body model's, or the same joints renamed (Mixamo's
// names), with longer or shorter arms, and another rest pose (T or A), the meshes bound again to
// it. Files for other programs, and avatars to test retargeting with (docs/avatars.md).

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::exporting::gltf {

struct RigOptions {
  std::string names = "canonical";  // "canonical" (the body model's names) or "mixamo"
  std::string restPose = "bind";    // "bind" (the body model's), "t-pose" or "a-pose"
  float armLength = 1.0f;           // the arms below the shoulders (rShoulder, lShoulder) scaled
};

struct Rig {
  plugin::BodySkeleton skeleton;         // renamed, its rest and inverse binds the new ones
  std::vector<std::string> sourceNames;  // each joint's name in the body model
  std::vector<float> scale;              // per joint: its translation's scale (arm joints)
  // Per joint: new rest world * old inverse bind, which takes a bound vertex onto the new rest.
  std::vector<glm::mat4> rebind;
  bool rebound = false;  // false: the body model's own rest, nothing to bind again

  // A posed local transform of the body model's joint `j` as the rig's.
  plugin::JointTransform local(std::size_t j, plugin::JointTransform t) const;
  // The level's meshes and morph targets bound to the new rest.
  void bindAgain(plugin::LevelOfDetail& level) const;
};

Result<Rig> makeRig(const plugin::BodyModel& model, const plugin::BodySkeleton& skeleton,
                    const RigOptions& options);

// Mixamo's name of a Signwright joint ("mixamorig:RightForeArm" for rElbow); others unchanged.
std::string mixamoName(const std::string& name);
// The VRM 1.0 humanoid bone of a Signwright joint ("rightLowerArm" for rElbow), "" for none.
std::string vrmBoneName(const std::string& name);

}  // namespace signwright::exporting::gltf
