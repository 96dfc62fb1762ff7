#pragma once
// The generated avatar's skeleton: the canonical body's joints (same names, same rest offsets and
// rotation axes, so locations on the body stay exact) plus one twist joint in the middle of each
// forearm. The canonical forearm turns as a whole at the elbow (rForearm.rotateA); the avatar
// gives half of that turn to the elbow and half to the twist joint so the sleeve and the skin of
// the forearm twist along its length instead of wringing at the elbow. Both halves turn about the
// same axis, which runs through the wrist, so the hand ends up exactly where the canonical FK
// puts it.
//
// The mesh is modelled in a bind posture (arms out in an A-pose, fingers spread, thumb away from
// the index), not in the zero posture: at zero the arms touch the hips and the fingers touch each
// other, and a surface modelled there would fuse them.

#include <array>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/skeleton.hpp"

namespace signwright::avatar {

struct RigRotation {
  Dof dof = Dof::center_x;
  Axis axis = Axis::X;
  float sign = 1.0f;      // +1 or -1, as in the canonical body
  float fraction = 1.0f;  // share of the DOF's angle this joint turns
};

struct RigJoint {
  std::string name;
  int parent = -1;
  glm::vec3 restTranslation{0.0f};
  glm::quat restRotation{1.0f, 0.0f, 0.0f, 0.0f};
  std::vector<RigRotation> rotations;  // applied in order after the rest rotation
  int canonical = -1;                  // the canonical joint it stands for, -1 for twist joints
};

class AvatarRig {
 public:
  AvatarRig();  // from the canonical body (1.75 m)

  std::size_t jointCount() const { return joints_.size(); }
  const std::vector<RigJoint>& joints() const { return joints_; }
  int find(std::string_view name) const;  // -1 when absent
  // The avatar joint standing for a canonical joint.
  int joint(CanonicalJoint canonical) const { return fromCanonical_[index(canonical)]; }
  int forearmTwist(Side side) const { return side == Side::Right ? rTwist_ : lTwist_; }

  // Local transforms of every joint for a posture (the root takes `center` and `orientation`).
  void localTransforms(const Posture& posture, std::span<plugin::JointTransform> local) const;
  // Model-space matrices from local transforms (parents precede children).
  void worldMatrices(std::span<const plugin::JointTransform> local,
                     std::span<glm::mat4> world) const;

  // The posture the mesh is modelled in (see the file comment) and the matching world matrices,
  // with the body at the origin.
  static Posture bindPosture();
  const std::vector<glm::mat4>& bindWorld() const { return bindWorld_; }
  glm::vec3 bindPosition(CanonicalJoint canonical) const {
    return glm::vec3(bindWorld_[static_cast<std::size_t>(joint(canonical))][3]);
  }
  const glm::mat4& bindMatrix(CanonicalJoint canonical) const {
    return bindWorld_[static_cast<std::size_t>(joint(canonical))];
  }

  // The skeleton as the BodyModel interface describes it (rest = bind pose).
  plugin::BodySkeleton bodySkeleton() const;

 private:
  std::vector<RigJoint> joints_;
  std::array<int, kCanonicalJointCount> fromCanonical_{};
  int rTwist_ = -1, lTwist_ = -1;
  std::vector<glm::mat4> bindWorld_;
  std::vector<plugin::JointTransform> bindLocal_;
};

}  // namespace signwright::avatar
