// Finger abduction, after flexion: its limits depend on the MCP flexion. One chain problem
// (chain_projection) over the four MCP abductions with the ring-pinky rule.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "constraints/chain_projection.hpp"
#include "constraints/hand_state.hpp"

namespace signwright::detail {

void solveAbduction(HandState& s, HandConstraintContext* context) {
  const HandConstraintTables& t = s.tables;
  const bool rules = s.on(ConstraintGroup::Abduction);
  ChainProblem chain;
  chain.count = kFingerCount;
  double scale[kFingerCount];
  for (std::size_t finger = 0; finger < kFingerCount; ++finger) {
    const std::size_t aa = fingerIndex(finger, FingerDof::McpAA);
    const std::size_t m = fingerIndex(finger, FingerDof::McpFE);
    scale[finger] = 1.0;
    if (rules) {
      // The fingers converge as the fist closes: the range shrinks with the MCP flexion.
      const double flexed = s.value(m) / s.schemaHi[m];
      scale[finger] = std::clamp(1.0 - flexed, static_cast<double>(t.convergenceMinimumScale), 1.0);
    }
    chain.lo[finger] = s.lo[aa] * scale[finger];
    chain.hi[finger] = s.hi[aa] * scale[finger];
    if (rules && finger == 1) {
      chain.lo[finger] =
          std::max(chain.lo[finger], -static_cast<double>(t.middleAbductionTolerance));
      chain.hi[finger] =
          std::min(chain.hi[finger], static_cast<double>(t.middleAbductionTolerance));
    }
    chain.target[finger] = s.value(aa);
    chain.weight[finger] = s.w[aa];
    if (s.isActive(aa)) {
      chain.lo[finger] = chain.hi[finger] =
          std::clamp(s.activeValue, chain.lo[finger], chain.hi[finger]);
    }
  }
  for (std::size_t pair = 0; pair + 1 < kFingerCount; ++pair) {
    chain.windowLo[pair] = -kInfinity;
    chain.windowHi[pair] = kInfinity;
  }
  // pinky.mcpAA - ring.mcpAA <= maxGap: the ring follows a far-abducted pinky.
  if (rules) chain.windowHi[2] = t.ringPinkyMaxGap;

  bool feasible = true;
  for (std::size_t finger = 0; finger < kFingerCount; ++finger) {
    const std::size_t aa = fingerIndex(finger, FingerDof::McpAA);
    feasible = feasible && within(s.value(aa), chain.lo[finger], chain.hi[finger]);
    if (s.isActive(aa)) feasible = feasible && near(s.value(aa), chain.lo[finger]);
  }
  const std::size_t ring = fingerIndex(2, FingerDof::McpAA),
                    pinky = fingerIndex(3, FingerDof::McpAA);
  feasible = feasible && (!rules || s.value(pinky) - s.value(ring) <=
                                        t.ringPinkyMaxGap + kFeasibilityTolerance);
  if (feasible) return;

  const ChainSolution solution = solveChain(chain);
  if (solution.relaxedWindows != 0 && context != nullptr) {
    context->markRelaxed(ConstraintGroup::Abduction);
  }
  for (std::size_t finger = 0; finger < kFingerCount; ++finger) {
    const std::size_t aa = fingerIndex(finger, FingerDof::McpAA);
    const double y = solution.y[finger];
    Cause why = s.staticCause(aa);
    if (rules) {
      const bool gapTight =
          (finger == 2 || finger == 3) && near(solution.y[3] - solution.y[2], t.ringPinkyMaxGap);
      if (gapTight) {
        why = {ConstraintGroup::Abduction, t.ringPinkyRule, t.ringPinkySource};
      } else if (finger == 1 && near(std::abs(y), t.middleAbductionTolerance) &&
                 t.middleAbductionTolerance < std::max(-s.lo[aa], s.hi[aa]) * scale[finger]) {
        why = {ConstraintGroup::Abduction, t.middleRule, t.middleSource};
      } else if (scale[finger] < 1.0 && !s.atBound(aa, y)) {
        why = {ConstraintGroup::Abduction, t.convergenceRule, t.convergenceSource};
      }
    }
    s.set(aa, y, why);
  }
}

}  // namespace signwright::detail
