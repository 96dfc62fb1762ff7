#pragma once
// Forward kinematics of one hand's digits only, for the solver's thumb contacts: the thumb tip and
// the finger tips in the frame of the joint the digits share (so arm, wrist and body pose do not
// matter), on the canonical body. Stack only; no allocation after the first call.

#include <array>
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

}  // namespace signwright::detail
