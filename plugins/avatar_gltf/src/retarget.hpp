#pragma once
// Canonical postures onto a humanoid skeleton of other proportions and another rest pose.
//
// Every mapped bone takes the world rotation its canonical joint made from the canonical rest,
// applied to the bone's own rest, after the canonical rest is aligned onto the avatar's: each
// limb bone's direction (to the next mapped bone) and the hand's plane (the index and little
// finger knuckles) are turned onto the avatar's at rest, so a T or A pose and any bone roll are
// allowed. Segment directions, and with them finger flexions and palm orientation, are then the
// canonical ones. The arm is then corrected by two-bone IK: the palm centre goes where the
// canonical palm is relative to the shoulder, scaled by the ratio of arm lengths (shoulder to
// wrist), with the hand's orientation kept.

#include <array>
#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "humanoid_map.hpp"
#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/posture.hpp"

namespace signwright::avatar {

class Retarget {
 public:
  // `skeleton` is placed in the body frame (faces +Z, +X the signer's left, feet on the floor).
  Retarget(const plugin::BodySkeleton& skeleton, const HumanoidMap& map);

  void pose(const Posture& posture, std::span<plugin::JointTransform> local) const;

  // Model-space matrices of every joint from local transforms.
  void world(std::span<const plugin::JointTransform> local, std::span<glm::mat4> out) const;

  float armScale(Side side) const { return armScale_[side == Side::Right ? 0 : 1]; }
  glm::vec3 palmCentre(Side side, std::span<const glm::mat4> world) const;
  // The palm centre in the frame of the avatar's hand at rest (rotation only, no scale).
  glm::vec3 palmLocal(Side side) const { return palmLocal_[side == Side::Right ? 0 : 1]; }

 private:
  struct ArmIk {
    int upper = -1, lower = -1, hand = -1;
    CanonicalJoint shoulder{}, elbow{}, wrist{}, palm{};
  };
  void solveArm(const ArmIk& arm, float scale, float handScale,
                std::span<const glm::mat4> canonical, std::span<const glm::quat> handWorld,
                std::span<plugin::JointTransform> local, std::vector<glm::mat4>& world) const;

  std::vector<int> parents_;
  std::vector<plugin::JointTransform> rest_;
  std::vector<int> canonicalOf_;   // avatar joint -> canonical joint, -1 when unmapped
  std::vector<glm::quat> offset_;  // per avatar joint: S^-1 * its rest world rotation
  std::array<glm::quat, kCanonicalJointCount> canonicalRestInverse_{};
  std::array<ArmIk, 2> arms_{};
  std::array<float, 2> armScale_{1.0f, 1.0f}, handScale_{1.0f, 1.0f};
  std::array<glm::vec3, 2> palmLocal_{};  // the palm centre in the avatar hand's frame
};

glm::quat rotationOf(const glm::mat4& m);

}  // namespace signwright::avatar
