// Finger flexion: MCP, PIP and DIP of the four fingers, as one chain problem (chain_projection)
// over the MCP flexions (uncoupled) or the PIP flexions with MCP = k PIP (coupled).
#include <algorithm>
#include <cstddef>

#include "constraints/chain_projection.hpp"
#include "constraints/hand_state.hpp"

namespace signwright::detail {
namespace {

struct FlexionSetup {
  bool intra = false, coupled = false, inter = false;
  double r = 0.0, k = 0.0;
  int activeFinger = -1;  // finger whose MCP the active joint determines (influence), -1 none
  Cause intraCause, couplingCause;
};

// One finger's flexion joints and their values before the solve.
struct FingerJoints {
  std::size_t m = 0, p = 0, d = 0;
  double m0 = 0.0, p0 = 0.0, d0 = 0.0;
};

FingerJoints fingerJoints(const HandState& s, std::size_t finger) {
  FingerJoints j;
  j.m = fingerIndex(finger, FingerDof::McpFE);
  j.p = fingerIndex(finger, FingerDof::PipFE);
  j.d = fingerIndex(finger, FingerDof::DipFE);
  j.m0 = s.value(j.m);
  j.p0 = s.value(j.p);
  j.d0 = s.value(j.d);
  return j;
}

// The groups in effect, and which finger the active joint bends at its MCP (the chain variable
// it pins) when the influence factors are on.
FlexionSetup flexionSetup(const HandState& s) {
  const HandConstraintTables& t = s.tables;
  FlexionSetup f;
  f.intra = s.on(ConstraintGroup::IntraFinger);
  f.coupled = s.on(ConstraintGroup::McpPipCoupling);
  f.inter = s.on(ConstraintGroup::InterFinger);
  f.r = t.dipPerPip;
  f.k = f.coupled ? s.options.mcpPipK : 0.0;
  f.intraCause = {ConstraintGroup::IntraFinger, t.intraRule, t.intraSource};
  f.couplingCause = {ConstraintGroup::McpPipCoupling, t.mcpPipRule, t.mcpPipSource};
  const bool influence = s.on(ConstraintGroup::InfluenceFactors);

  int pinnedFinger = -1;
  for (std::size_t finger = 0; finger < kFingerCount && s.active >= 0; ++finger) {
    const std::size_t a = static_cast<std::size_t>(s.active);
    const bool isMcp = a == fingerIndex(finger, FingerDof::McpFE);
    const bool isPip = a == fingerIndex(finger, FingerDof::PipFE);
    const bool isDip = a == fingerIndex(finger, FingerDof::DipFE);
    if (!f.coupled && isMcp) pinnedFinger = static_cast<int>(finger);
    if (f.coupled && (isPip || (isMcp && f.k > 0.0) || (isDip && f.intra))) {
      pinnedFinger = static_cast<int>(finger);
    }
  }
  if (influence) f.activeFinger = pinnedFinger;
  return f;
}

// The allowed influence box of passive finger p given the active finger's MCP flexion.
void influenceBox(const HandState& s, std::size_t activeFinger, std::size_t p, double activeMcp,
                  double& lo, double& hi) {
  const double factor = s.tables.influenceFactor(activeFinger, p, static_cast<float>(activeMcp));
  lo = activeMcp - factor;
  hi = activeMcp + factor;
}

bool flexionFeasible(const HandState& s, const FlexionSetup& f, double activeMcp) {
  for (std::size_t finger = 0; finger < kFingerCount; ++finger) {
    const FingerJoints j = fingerJoints(s, finger);
    for (std::size_t joint : {j.m, j.p, j.d}) {
      if (!within(s.value(joint), s.lo[joint], s.hi[joint])) return false;
    }
    if (f.intra && !near(j.d0, f.r * j.p0)) return false;
    if (f.coupled && !near(j.m0, f.k * j.p0)) return false;
    if (f.activeFinger >= 0 && finger != static_cast<std::size_t>(f.activeFinger)) {
      double lo = 0.0, hi = 0.0;
      influenceBox(s, static_cast<std::size_t>(f.activeFinger), finger, activeMcp, lo, hi);
      if (!within(j.m0, lo, hi)) return false;
    }
  }
  if (f.inter) {
    for (std::size_t pair = 0; pair + 1 < kFingerCount; ++pair) {
      const double difference = s.value(fingerIndex(pair + 1, FingerDof::McpFE)) -
                                s.value(fingerIndex(pair, FingerDof::McpFE));
      if (!within(difference, s.tables.pairLower[pair], s.tables.pairUpper[pair])) return false;
    }
  }
  return true;
}

// The chain: y = MCP flexion (uncoupled) or y = PIP flexion with MCP = k y (coupled).
struct FlexionChain {
  ChainProblem chain;
  double pipBoxLo[kFingerCount], pipBoxHi[kFingerCount];  // PIP parameter box with the 2/3 rule
  double mcpScale = 1.0;                                  // MCP flexion per chain unit
  double activeMcp = 0.0;
  bool relaxedInfluence = false;
};

// One finger's chain variable: its target, weight and box, pinned where the active joint is one
// of the finger's.
void chainVariable(const HandState& s, const FlexionSetup& f, std::size_t finger, FlexionChain& c) {
  ChainProblem& chain = c.chain;
  const FingerJoints j = fingerJoints(s, finger);
  c.pipBoxLo[finger] = s.lo[j.p];
  c.pipBoxHi[finger] = s.hi[j.p];
  bool ignored = false;
  if (f.intra) {
    intersect(c.pipBoxLo[finger], c.pipBoxHi[finger], s.lo[j.d] / f.r, s.hi[j.d] / f.r, ignored);
  }
  if (!f.coupled) {
    chain.target[finger] = j.m0;
    chain.weight[finger] = s.w[j.m];
    chain.lo[finger] = s.lo[j.m];
    chain.hi[finger] = s.hi[j.m];
    if (s.isActive(j.m)) chain.lo[finger] = chain.hi[finger] = s.activeValue;
    return;
  }
  double weight = s.w[j.p] + f.k * f.k * s.w[j.m];
  double sum = s.w[j.p] * j.p0 + f.k * s.w[j.m] * j.m0;
  if (f.intra) {
    weight += f.r * f.r * s.w[j.d];
    sum += f.r * s.w[j.d] * j.d0;
  }
  chain.weight[finger] = weight;
  chain.target[finger] = sum / weight;
  chain.lo[finger] = c.pipBoxLo[finger];
  chain.hi[finger] = c.pipBoxHi[finger];
  if (f.k > 0.0) {
    intersect(chain.lo[finger], chain.hi[finger], s.lo[j.m] / f.k, s.hi[j.m] / f.k, ignored);
  }
  double pin = 0.0;
  bool pinned = true;
  if (s.isActive(j.p)) {
    pin = s.activeValue;
  } else if (s.isActive(j.m) && f.k > 0.0) {
    pin = s.activeValue / f.k;
  } else if (s.isActive(j.d) && f.intra) {
    pin = s.activeValue / f.r;
  } else {
    pinned = false;
  }
  if (pinned) {
    chain.lo[finger] = chain.hi[finger] = std::clamp(pin, chain.lo[finger], chain.hi[finger]);
  }
}

// The other fingers' MCPs within the influence box of the active finger's.
void boundByInfluence(const HandState& s, const FlexionSetup& f, FlexionChain& c) {
  if (f.activeFinger < 0) return;
  ChainProblem& chain = c.chain;
  c.activeMcp = chain.lo[static_cast<std::size_t>(f.activeFinger)] * c.mcpScale;
  for (std::size_t finger = 0; finger < kFingerCount; ++finger) {
    if (static_cast<int>(finger) == f.activeFinger || c.mcpScale <= 0.0) continue;
    double lo = 0.0, hi = 0.0;
    influenceBox(s, static_cast<std::size_t>(f.activeFinger), finger, c.activeMcp, lo, hi);
    intersect(chain.lo[finger], chain.hi[finger], lo / c.mcpScale, hi / c.mcpScale,
              c.relaxedInfluence);
  }
}

FlexionChain flexionChain(const HandState& s, const FlexionSetup& f) {
  FlexionChain c;
  c.chain.count = kFingerCount;
  for (std::size_t finger = 0; finger < kFingerCount; ++finger) chainVariable(s, f, finger, c);
  c.mcpScale = f.coupled ? f.k : 1.0;
  boundByInfluence(s, f, c);
  for (std::size_t pair = 0; pair + 1 < kFingerCount; ++pair) {
    const bool bounded = f.inter && c.mcpScale > 0.0;
    c.chain.windowLo[pair] = bounded ? s.tables.pairLower[pair] / c.mcpScale : -kInfinity;
    c.chain.windowHi[pair] = bounded ? s.tables.pairUpper[pair] / c.mcpScale : kInfinity;
  }
  return c;
}

// Why the MCP ended where it did: the bound that stopped it on the side it moved from (an
// influence bound, a neighbour's limit), else the coupling, else its static range.
Cause mcpCause(const HandState& s, const FlexionSetup& f, const FlexionChain& c,
               const ChainSolution& solution, std::size_t finger, const FingerJoints& j) {
  const HandConstraintTables& t = s.tables;
  const double mcp = solution.y[finger] * c.mcpScale;
  const bool raised = mcp > j.m0;
  if (f.activeFinger >= 0 && static_cast<int>(finger) != f.activeFinger) {
    double lo = 0.0, hi = 0.0;
    influenceBox(s, static_cast<std::size_t>(f.activeFinger), finger, c.activeMcp, lo, hi);
    const auto a = static_cast<std::size_t>(f.activeFinger);
    const auto subrange = static_cast<std::size_t>(t.subrangeOf(static_cast<float>(c.activeMcp)));
    if (near(mcp, raised ? lo : hi)) {
      return {ConstraintGroup::InfluenceFactors, t.influenceRule[a][subrange][finger],
              t.influenceSource[a][subrange]};
    }
  }
  if (f.inter) {
    // As limits of this finger: the left pair (finger-1, finger) bounds it from below at its
    // lower end and from above at its upper end; the right pair (finger, finger+1) the other way
    // round.
    int line = -1;  // 0: its dmax line, 1: its dmin line
    if (finger > 0) {
      const double difference = mcp - solution.y[finger - 1] * c.mcpScale;
      if (raised && near(difference, t.pairLower[finger - 1])) line = 1;
      if (!raised && near(difference, t.pairUpper[finger - 1])) line = 0;
    }
    if (line < 0 && finger + 1 < kFingerCount) {
      const double difference = solution.y[finger + 1] * c.mcpScale - mcp;
      if (!raised && near(difference, t.pairLower[finger])) line = 0;
      if (raised && near(difference, t.pairUpper[finger])) line = 1;
    }
    if (line >= 0) {
      const auto l = static_cast<std::size_t>(line);
      return {ConstraintGroup::InterFinger, t.lineRule[finger][l], t.lineSource[finger][l]};
    }
  }
  if (f.coupled && !(s.atBound(j.m, mcp) && near(j.m0, f.k * j.p0))) return f.couplingCause;
  return s.staticCause(j.m);
}

// Uncoupled: the MCP at the chain's value, the PIP and DIP on their own (on the 2/3 rule's line
// with the intra-finger group).
void writeUncoupled(HandState& s, const FlexionSetup& f, const FlexionChain& c, std::size_t finger,
                    const FingerJoints& j, double mcp, const Cause& why) {
  s.set(j.m, mcp, why);
  if (!f.intra) {
    s.set(j.p, std::clamp(j.p0, s.lo[j.p], s.hi[j.p]), s.staticCause(j.p));
    s.set(j.d, std::clamp(j.d0, s.lo[j.d], s.hi[j.d]), s.staticCause(j.d));
    return;
  }
  double q = 0.0;
  if (s.isActive(j.p)) {
    q = s.activeValue;
  } else if (s.isActive(j.d)) {
    q = s.activeValue / f.r;
  } else {
    q = (s.w[j.p] * j.p0 + f.r * s.w[j.d] * j.d0) / (s.w[j.p] + f.r * f.r * s.w[j.d]);
  }
  q = std::clamp(q, c.pipBoxLo[finger], c.pipBoxHi[finger]);
  const bool wasCoupled = near(j.d0, f.r * j.p0);
  s.set(j.p, q, wasCoupled && !s.isActive(j.d) ? s.staticCause(j.p) : f.intraCause);
  s.set(j.d, f.r * q,
        wasCoupled && !s.isActive(j.p) && s.atBound(j.d, f.r * q) ? s.staticCause(j.d)
                                                                  : f.intraCause);
}

// Coupled: the PIP at the chain's value y, the MCP at k y, the DIP at r y with the intra-finger
// group.
void writeCoupled(HandState& s, const FlexionSetup& f, const FingerJoints& j, double y, double mcp,
                  const Cause& why) {
  s.set(j.m, mcp, why);
  const bool dipDecides = f.intra && (s.isActive(j.d) || !near(j.d0, f.r * j.p0));
  const bool mcpDecides =
      s.isActive(j.m) || !near(j.m0, f.k * j.p0) || why.group != ConstraintGroup::McpPipCoupling;
  s.set(j.p, y, dipDecides ? f.intraCause : (mcpDecides ? f.couplingCause : s.staticCause(j.p)));
  if (f.intra) {
    s.set(j.d, f.r * y, f.intraCause);
  } else {
    s.set(j.d, std::clamp(j.d0, s.lo[j.d], s.hi[j.d]), s.staticCause(j.d));
  }
}

}  // namespace

void solveFlexion(HandState& s, HandConstraintContext* context) {
  const FlexionSetup f = flexionSetup(s);
  const FlexionChain c = flexionChain(s, f);
  if (flexionFeasible(s, f, c.activeMcp) && !c.relaxedInfluence) return;
  if (c.relaxedInfluence && context != nullptr) {
    context->markRelaxed(ConstraintGroup::InfluenceFactors);
  }

  const ChainSolution solution = solveChain(c.chain);
  if (solution.relaxedWindows != 0 && context != nullptr) {
    context->markRelaxed(ConstraintGroup::InterFinger);
  }
  for (std::size_t finger = 0; finger < kFingerCount; ++finger) {
    const FingerJoints j = fingerJoints(s, finger);
    const double y = solution.y[finger];
    const double mcp = y * c.mcpScale;
    const Cause why = mcpCause(s, f, c, solution, finger, j);
    if (f.coupled) {
      writeCoupled(s, f, j, y, mcp, why);
    } else {
      writeUncoupled(s, f, c, finger, j, mcp, why);
    }
  }
}

}  // namespace signwright::detail
