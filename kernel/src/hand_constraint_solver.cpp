#include "signwright/kernel/hand_constraint_solver.hpp"

#include <algorithm>
#include <cmath>

#include "constraints/hand_state.hpp"

namespace signwright {

const HandConstraintOptions HandConstraintSolver::kDefaultOptions{};

std::uint32_t enabledConstraintGroups(const Posture& posture,
                                      const HandConstraintOptions& options) {
  std::uint32_t groups = kDefaultConstraintGroups;
  if (options.mcpPipCoupling) groups |= constraintBit(ConstraintGroup::McpPipCoupling);
  return groups & ~posture.constraintsOff;
}

namespace detail {
namespace {

bool thumbIsActive(const HandState& s) {
  return s.active >= 0 && static_cast<std::size_t>(s.active) < kThumbDofCount;
}

}  // namespace

bool runHandSolve(const HandSolveInput& input) {
  HandState s(*input.tables, *input.options);
  s.groups = input.enabledGroups;
  s.first = index(handFirstDof(input.side));
  s.x = input.dofs.data() + s.first;
  const bool limits = s.on(ConstraintGroup::StaticLimits);
  float before[kHandDofCount];
  for (std::size_t j = 0; j < kHandDofCount; ++j) {
    before[j] = s.x[j];
    s.schemaLo[j] = s.tables.staticMin[s.first + j];
    s.schemaHi[j] = s.tables.staticMax[s.first + j];
    s.lo[j] = limits ? s.schemaLo[j] : -kUnlimitedAngle;
    s.hi[j] = limits ? s.schemaHi[j] : kUnlimitedAngle;
    s.w[j] = input.weights.empty() ? 1.0 : static_cast<double>(input.weights[j]);
  }
  if (input.active) {
    s.active = static_cast<int>(index(*input.active) - s.first);
    const auto a = static_cast<std::size_t>(s.active);
    s.activeValue = std::clamp(static_cast<double>(s.x[a]), s.lo[a], s.hi[a]);
  }

  solveFlexion(s, input.context);
  solveAbduction(s, input.context);
  for (std::size_t finger = 0; finger < kFingerCount; ++finger) {
    clampToBox(s, fingerIndex(finger, FingerDof::McpTwist));
  }
  solveThumb(s);
  if ((input.thumbContacts & kAllThumbContacts) != 0 && !thumbIsActive(s))
    keepThumbContacts(s, input);

  if (input.context != nullptr) {
    for (std::size_t j = 0; j < kHandDofCount; ++j) {
      if (s.x[j] == before[j]) continue;
      input.context->record({static_cast<Dof>(s.first + j), before[j], s.x[j], s.cause[j].group,
                             s.cause[j].rule, s.cause[j].source});
    }
  }
  return true;
}

bool validHandSolve(const HandSolveInput& input) {
  if (input.tables == nullptr || input.options == nullptr) return false;
  if (input.dofs.size() < kDofCount) return false;
  if (input.side != Side::Right && input.side != Side::Left) return false;
  if ((input.enabledGroups & ~kAllConstraintGroups) != 0) return false;
  const std::size_t first = index(handFirstDof(input.side));
  if (input.active &&
      (index(*input.active) < first || index(*input.active) >= first + kHandDofCount)) {
    return false;
  }
  if (!input.weights.empty()) {
    if (input.weights.size() != kHandDofCount) return false;
    for (float weight : input.weights) {
      if (!(weight > 0.0f) || !std::isfinite(weight)) return false;
    }
  }
  const HandConstraintOptions& options = *input.options;
  if (!(options.mcpPipK >= input.tables->mcpPipKMin &&
        options.mcpPipK <= input.tables->mcpPipKMax)) {
    return false;
  }
  if (options.thumbWeakA &&
      !(*options.thumbWeakA >= input.tables->thumbWeakAMin && std::isfinite(*options.thumbWeakA))) {
    return false;
  }
  for (std::size_t j = 0; j < kHandDofCount; ++j) {
    if (!std::isfinite(input.dofs[first + j])) return false;
  }
  return true;
}

}  // namespace detail

namespace {

// The active DOF if it is one of the hand's on `side`.
std::optional<Dof> activeOnHand(std::optional<Dof> active, Side side) {
  const std::size_t first = index(handFirstDof(side));
  if (active && index(*active) >= first && index(*active) < first + kHandDofCount) return active;
  return std::nullopt;
}

}  // namespace

bool HandConstraintSolver::Validate() const {
  return detail::validHandSolve(
      {dofs, side, enabledGroups, active, weights, tables, options, context, thumbContacts});
}

bool HandConstraintSolver::Run() const {
  const detail::HandSolveInput input{dofs,   side,    enabledGroups, active,       weights,
                                     tables, options, context,       thumbContacts};
  if (!detail::validHandSolve(input)) return false;
  return detail::runHandSolve(input);
}

bool solvePosture(Posture& posture, const HandConstraintOptions& options, std::optional<Dof> active,
                  HandConstraintContext* context) {
  const HandConstraintTables& tables = handConstraintTables();
  const std::uint32_t groups = enabledConstraintGroups(posture, options);
  const std::array<float, kDofCount> original = posture.dofs;
  HandConstraintSolver job;
  job.dofs = posture.dofs;
  job.enabledGroups = groups;
  job.tables = &tables;
  job.options = &options;
  job.context = context;
  for (Side side : {Side::Right, Side::Left}) {
    job.side = side;
    job.active = activeOnHand(active, side);
    if (!job.Validate()) return false;
  }
  if (groups & constraintBit(ConstraintGroup::StaticLimits)) {
    // Arms, wrists, head and body: static limits only.
    const std::size_t right = index(handFirstDof(Side::Right)),
                      left = index(handFirstDof(Side::Left));
    for (std::size_t i = 0; i < kDofCount; ++i) {
      if ((i >= right && i < right + kHandDofCount) || (i >= left && i < left + kHandDofCount)) {
        continue;
      }
      const float clamped = std::clamp(posture.dofs[i], tables.staticMin[i], tables.staticMax[i]);
      if (clamped == posture.dofs[i]) continue;
      if (context != nullptr) {
        context->record({static_cast<Dof>(i), posture.dofs[i], clamped,
                         ConstraintGroup::StaticLimits, tables.staticRule[i],
                         tables.staticSource[i]});
      }
      posture.dofs[i] = clamped;
    }
  }
  for (Side side : {Side::Right, Side::Left}) {
    job.side = side;
    job.active = activeOnHand(active, side);
    job.thumbContacts = posture.thumbContacts[sideIndex(side)];
    job.Run();
  }
  if (posture.dofs != original) posture.computed.valid = false;
  return true;
}

}  // namespace signwright
