#pragma once
// Forward kinematics of one hand's digits only, for the solver's thumb contacts: the thumb tip and
// the finger tips in the frame of the joint the digits share (so arm, wrist and body pose do not
// matter), on the canonical body. The chains are flattened into fixed arrays on first use; every
// call after that works on the stack and never allocates.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "signwright/kernel/dof.hpp"

namespace signwright::detail {

// Tip positions (metres) of the thumb and of the fingers named by `fingers` (bit finger - 1, as
// ThumbContacts), given a posture's DOFs (kDofCount values). Unrequested finger tips are zero.
struct DigitTips {
  glm::vec3 thumb{0.0f};
  std::array<glm::vec3, 4> finger{};  // index .. pinky
};
DigitTips digitTips(std::span<const float> dofs, Side side, unsigned fingers);
glm::vec3 thumbTip(std::span<const float> dofs, Side side);
// The tips of the fingers `fingers` names, packed in finger order into `out` (popcount entries).
void fingerTips(std::span<const float> dofs, Side side, unsigned fingers, glm::vec3* out);

// The thumb tip (as thumbTip) and how it moves with each rotation of the thumb chain, root first:
// a rotation about the world axis a through the point o moves the tip at d tip / d angle =
// a x (tip - o), and, for two rotations k before l (or k = l), d2 tip / d angle_k d angle_l =
// a_k x (a_l x (tip - o_l)). Axes are scaled by the rotation's sign and degrees to radians, so
// the derivatives are per degree of the DOF.
struct ThumbChainMotion {
  static constexpr std::size_t kMaxRotations = 8;
  glm::vec3 tip{0.0f};
  std::size_t count = 0;
  std::array<std::uint8_t, kMaxRotations> dof{};    // the ThumbDof each rotation turns by
  std::array<glm::vec3, kMaxRotations> axis{};      // world axis, radians per degree
  std::array<glm::vec3, kMaxRotations> velocity{};  // d tip / d DOF: axis x (tip - centre)
};
void thumbChainMotion(std::span<const float> dofs, Side side, ThumbChainMotion& out);

}  // namespace signwright::detail
