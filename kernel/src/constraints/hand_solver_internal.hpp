#pragma once
// Shared by the hand constraint solver and the partial-observation solve.

#include <optional>
#include <span>
#include <string_view>

#include "signwright/kernel/hand_constraint_solver.hpp"

namespace signwright::detail {

// A configuration closer than this (degrees) to satisfying a constraint satisfies it: the solver
// leaves it untouched, which makes solve(solve(x)) == solve(x) exact despite float rounding.
inline constexpr double kFeasibilityTolerance = 1e-4;
// With static limits off a joint may leave its range but stays within a full turn (as in the
// posture document).
inline constexpr double kUnlimitedAngle = 360.0;

struct Cause {
  ConstraintGroup group = ConstraintGroup::StaticLimits;
  std::string_view rule;
  std::string_view source;
};

struct HandSolveInput {
  std::span<float> dofs;
  Side side{};
  std::uint32_t enabledGroups = 0;
  std::optional<Dof> active;
  std::span<const float> weights;
  const HandConstraintTables* tables = nullptr;
  const HandConstraintOptions* options = nullptr;
  HandConstraintContext* context = nullptr;
  ThumbContacts thumbContacts = 0;
};

bool validHandSolve(const HandSolveInput& input);
bool runHandSolve(const HandSolveInput& input);  // requires validHandSolve(input)

}  // namespace signwright::detail
