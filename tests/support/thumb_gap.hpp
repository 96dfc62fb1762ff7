#pragma once
// For tests of thumb contacts: how far the thumb tip is from a finger tip, by the canonical body's
// forward kinematics.
#include <array>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/forward_kinematics.hpp"

namespace signwright::test {

// Thumb tip to the tip of `finger` (index .. pinky) on `side`, metres.
inline float thumbTipGap(const Posture& posture, Side side, Digit finger) {
  static constexpr SideJoint kTips[5] = {SideJoint::ThumbTip, SideJoint::IndexTip,
                                         SideJoint::MiddleTip, SideJoint::RingTip,
                                         SideJoint::PinkyTip};
  Posture p = posture;
  std::array<glm::mat4, kCanonicalJointCount> world;
  fillComputedFields(p, world);
  const auto at = [&](SideJoint joint) {
    return glm::vec3(world[index(sideJoint(side, joint))][3]);
  };
  return glm::length(at(SideJoint::ThumbTip) - at(kTips[static_cast<std::size_t>(finger)]));
}

}  // namespace signwright::test
