#include "signwright/kernel/hand_constraint_solver.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <iterator>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "constraints/chain_projection.hpp"
#include "constraints/hand_chain.hpp"
#include "constraints/hand_solver_internal.hpp"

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

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Local indices inside a hand block.
constexpr std::size_t thumbIndex(ThumbDof joint) {
  return static_cast<std::size_t>(joint);
}
constexpr std::size_t fingerIndex(std::size_t finger, FingerDof joint) {
  return kThumbDofCount + finger * kFingerDofCount + static_cast<std::size_t>(joint);
}

bool near(double a, double b) {
  return std::abs(a - b) <= kFeasibilityTolerance;
}
bool within(double value, double lo, double hi) {
  return value >= lo - kFeasibilityTolerance && value <= hi + kFeasibilityTolerance;
}

// The per-solve working state: values, boxes, weights, the active joint and each change's cause.
struct HandState {
  const HandConstraintTables& tables;
  const HandConstraintOptions& options;
  std::uint32_t groups = 0;
  std::size_t first = 0;  // global index of the hand block's first DOF
  float* x = nullptr;     // the hand block, in place
  // Filled for every joint by runHandSolve before use (not zeroed first: this is the hot path).
  double lo[kHandDofCount];
  double hi[kHandDofCount];
  double schemaLo[kHandDofCount];
  double schemaHi[kHandDofCount];
  double w[kHandDofCount];
  int active = -1;  // local index, -1 for none
  double activeValue = 0.0;
  // Written by set() whenever a joint changes, and read only for joints that changed.
  Cause cause[kHandDofCount];

  HandState(const HandConstraintTables& t, const HandConstraintOptions& o)
      : tables(t), options(o) {}

  bool on(ConstraintGroup group) const { return (groups & constraintBit(group)) != 0; }
  bool isActive(std::size_t j) const { return active == static_cast<int>(j); }
  double value(std::size_t j) const { return x[j]; }
  void set(std::size_t j, double v, const Cause& why) {
    const float f = static_cast<float>(v);
    if (f != x[j]) {
      x[j] = f;
      cause[j] = why;
    }
  }
  Cause staticCause(std::size_t j) const {
    return {ConstraintGroup::StaticLimits, tables.staticRule[first + j],
            tables.staticSource[first + j]};
  }
  // At one of the box ends (of the static limits in effect).
  bool atBound(std::size_t j, double v) const { return near(v, lo[j]) || near(v, hi[j]); }
};

// ---- Finger flexion: MCP, PIP, DIP of the four fingers ----

struct FlexionSetup {
  bool intra = false, coupled = false, inter = false;
  double r = 0.0, k = 0.0;
  int activeFinger = -1;  // finger whose MCP the active joint determines (influence), -1 none
};

// The allowed influence box of passive finger p given the active finger's MCP flexion.
void influenceBox(const HandState& s, std::size_t activeFinger, std::size_t p, double activeMcp,
                  double& lo, double& hi) {
  const double factor = s.tables.influenceFactor(activeFinger, p, static_cast<float>(activeMcp));
  lo = activeMcp - factor;
  hi = activeMcp + factor;
}

bool flexionFeasible(const HandState& s, const FlexionSetup& f, double activeMcp) {
  for (std::size_t finger = 0; finger < kFingerCount; ++finger) {
    const std::size_t m = fingerIndex(finger, FingerDof::McpFE),
                      p = fingerIndex(finger, FingerDof::PipFE),
                      d = fingerIndex(finger, FingerDof::DipFE);
    for (std::size_t j : {m, p, d}) {
      if (!within(s.value(j), s.lo[j], s.hi[j])) return false;
    }
    if (f.intra && !near(s.value(d), f.r * s.value(p))) return false;
    if (f.coupled && !near(s.value(m), f.k * s.value(p))) return false;
    if (f.activeFinger >= 0 && finger != static_cast<std::size_t>(f.activeFinger)) {
      double lo = 0.0, hi = 0.0;
      influenceBox(s, static_cast<std::size_t>(f.activeFinger), finger, activeMcp, lo, hi);
      if (!within(s.value(m), lo, hi)) return false;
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

// Intersects [lo, hi] with [lo2, hi2]; when they do not meet, the first box wins at its end
// nearest to the second (and `relaxed` is set).
void intersect(double& lo, double& hi, double lo2, double hi2, bool& relaxed) {
  const double newLo = std::max(lo, lo2), newHi = std::min(hi, hi2);
  if (newLo <= newHi) {
    lo = newLo;
    hi = newHi;
    return;
  }
  relaxed = true;
  const double end = hi2 < lo ? lo : hi;
  lo = hi = end;
}

void solveFlexion(HandState& s, HandConstraintContext* context) {
  FlexionSetup f;
  f.intra = s.on(ConstraintGroup::IntraFinger);
  f.coupled = s.on(ConstraintGroup::McpPipCoupling);
  f.inter = s.on(ConstraintGroup::InterFinger);
  f.r = s.tables.dipPerPip;
  f.k = f.coupled ? s.options.mcpPipK : 0.0;
  const bool influence = s.on(ConstraintGroup::InfluenceFactors);

  // Which finger the active joint bends at its MCP, and the chain variable it pins.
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

  // The chain: y = MCP flexion (uncoupled) or y = PIP flexion with MCP = k y (coupled).
  ChainProblem chain;
  chain.count = kFingerCount;
  double pipBoxLo[kFingerCount], pipBoxHi[kFingerCount];  // PIP parameter box with the 2/3 rule
  bool relaxedInfluence = false;
  for (std::size_t finger = 0; finger < kFingerCount; ++finger) {
    const std::size_t m = fingerIndex(finger, FingerDof::McpFE),
                      p = fingerIndex(finger, FingerDof::PipFE),
                      d = fingerIndex(finger, FingerDof::DipFE);
    pipBoxLo[finger] = s.lo[p];
    pipBoxHi[finger] = s.hi[p];
    bool ignored = false;
    if (f.intra) {
      intersect(pipBoxLo[finger], pipBoxHi[finger], s.lo[d] / f.r, s.hi[d] / f.r, ignored);
    }
    if (!f.coupled) {
      chain.target[finger] = s.value(m);
      chain.weight[finger] = s.w[m];
      chain.lo[finger] = s.lo[m];
      chain.hi[finger] = s.hi[m];
      if (s.isActive(m)) chain.lo[finger] = chain.hi[finger] = s.activeValue;
    } else {
      double weight = s.w[p] + f.k * f.k * s.w[m];
      double sum = s.w[p] * s.value(p) + f.k * s.w[m] * s.value(m);
      if (f.intra) {
        weight += f.r * f.r * s.w[d];
        sum += f.r * s.w[d] * s.value(d);
      }
      chain.weight[finger] = weight;
      chain.target[finger] = sum / weight;
      chain.lo[finger] = pipBoxLo[finger];
      chain.hi[finger] = pipBoxHi[finger];
      if (f.k > 0.0) {
        intersect(chain.lo[finger], chain.hi[finger], s.lo[m] / f.k, s.hi[m] / f.k, ignored);
      }
      double pin = 0.0;
      bool pinned = true;
      if (s.isActive(p)) {
        pin = s.activeValue;
      } else if (s.isActive(m) && f.k > 0.0) {
        pin = s.activeValue / f.k;
      } else if (s.isActive(d) && f.intra) {
        pin = s.activeValue / f.r;
      } else {
        pinned = false;
      }
      if (pinned) {
        chain.lo[finger] = chain.hi[finger] = std::clamp(pin, chain.lo[finger], chain.hi[finger]);
      }
    }
  }
  const double mcpScale = f.coupled ? f.k : 1.0;  // MCP flexion per chain unit
  double activeMcp = 0.0;
  if (f.activeFinger >= 0) {
    activeMcp = chain.lo[static_cast<std::size_t>(f.activeFinger)] * mcpScale;
    for (std::size_t finger = 0; finger < kFingerCount; ++finger) {
      if (static_cast<int>(finger) == f.activeFinger || mcpScale <= 0.0) continue;
      double lo = 0.0, hi = 0.0;
      influenceBox(s, static_cast<std::size_t>(f.activeFinger), finger, activeMcp, lo, hi);
      intersect(chain.lo[finger], chain.hi[finger], lo / mcpScale, hi / mcpScale, relaxedInfluence);
    }
  }
  for (std::size_t pair = 0; pair + 1 < kFingerCount; ++pair) {
    const bool bounded = f.inter && mcpScale > 0.0;
    chain.windowLo[pair] = bounded ? s.tables.pairLower[pair] / mcpScale : -kInfinity;
    chain.windowHi[pair] = bounded ? s.tables.pairUpper[pair] / mcpScale : kInfinity;
  }

  if (flexionFeasible(s, f, activeMcp) && !relaxedInfluence) return;
  if (relaxedInfluence && context != nullptr) {
    context->markRelaxed(ConstraintGroup::InfluenceFactors);
  }

  const ChainSolution solution = solveChain(chain);
  if (solution.relaxedWindows != 0 && context != nullptr) {
    context->markRelaxed(ConstraintGroup::InterFinger);
  }

  const HandConstraintTables& t = s.tables;
  const Cause intraCause{ConstraintGroup::IntraFinger, t.intraRule, t.intraSource};
  const Cause couplingCause{ConstraintGroup::McpPipCoupling, t.mcpPipRule, t.mcpPipSource};
  for (std::size_t finger = 0; finger < kFingerCount; ++finger) {
    const std::size_t m = fingerIndex(finger, FingerDof::McpFE),
                      p = fingerIndex(finger, FingerDof::PipFE),
                      d = fingerIndex(finger, FingerDof::DipFE);
    const double m0 = s.value(m), p0 = s.value(p), d0 = s.value(d);
    const double y = solution.y[finger];
    const double mcp = y * mcpScale;

    // Why the MCP ended where it did: the bound that stopped it on the side it moved from (an
    // influence bound, a neighbour's limit), else the coupling, else its static range.
    const bool raised = mcp > m0;
    Cause mcpCause = f.coupled ? couplingCause : s.staticCause(m);
    bool decided = false;
    if (f.activeFinger >= 0 && static_cast<int>(finger) != f.activeFinger) {
      double lo = 0.0, hi = 0.0;
      influenceBox(s, static_cast<std::size_t>(f.activeFinger), finger, activeMcp, lo, hi);
      const auto a = static_cast<std::size_t>(f.activeFinger);
      const auto subrange = static_cast<std::size_t>(t.subrangeOf(static_cast<float>(activeMcp)));
      if (near(mcp, raised ? lo : hi)) {
        mcpCause = {ConstraintGroup::InfluenceFactors, t.influenceRule[a][subrange][finger],
                    t.influenceSource[a][subrange]};
        decided = true;
      }
    }
    if (!decided && f.inter) {
      // As limits of this finger: the left pair (finger-1, finger) bounds it from below at its
      // lower end and from above at its upper end; the right pair (finger, finger+1) the other way
      // round.
      int line = -1;  // 0: its dmax line, 1: its dmin line
      if (finger > 0) {
        const double difference = mcp - solution.y[finger - 1] * mcpScale;
        if (raised && near(difference, t.pairLower[finger - 1])) line = 1;
        if (!raised && near(difference, t.pairUpper[finger - 1])) line = 0;
      }
      if (line < 0 && finger + 1 < kFingerCount) {
        const double difference = solution.y[finger + 1] * mcpScale - mcp;
        if (!raised && near(difference, t.pairLower[finger])) line = 0;
        if (raised && near(difference, t.pairUpper[finger])) line = 1;
      }
      if (line >= 0) {
        const auto l = static_cast<std::size_t>(line);
        mcpCause = {ConstraintGroup::InterFinger, t.lineRule[finger][l], t.lineSource[finger][l]};
        decided = true;
      }
    }
    if (!decided && f.coupled && s.atBound(m, mcp) && near(m0, f.k * p0)) {
      mcpCause = s.staticCause(m);
    }

    if (!f.coupled) {
      s.set(m, mcp, mcpCause);
      if (f.intra) {
        double q = 0.0;
        if (s.isActive(p)) {
          q = s.activeValue;
        } else if (s.isActive(d)) {
          q = s.activeValue / f.r;
        } else {
          q = (s.w[p] * p0 + f.r * s.w[d] * d0) / (s.w[p] + f.r * f.r * s.w[d]);
        }
        q = std::clamp(q, pipBoxLo[finger], pipBoxHi[finger]);
        const bool wasCoupled = near(d0, f.r * p0);
        s.set(p, q, wasCoupled && !s.isActive(d) ? s.staticCause(p) : intraCause);
        s.set(
            d, f.r * q,
            wasCoupled && !s.isActive(p) && s.atBound(d, f.r * q) ? s.staticCause(d) : intraCause);
      } else {
        s.set(p, std::clamp(p0, s.lo[p], s.hi[p]), s.staticCause(p));
        s.set(d, std::clamp(d0, s.lo[d], s.hi[d]), s.staticCause(d));
      }
    } else {
      s.set(m, mcp, mcpCause);
      const bool dipDecides = f.intra && (s.isActive(d) || !near(d0, f.r * p0));
      const bool mcpDecides =
          s.isActive(m) || !near(m0, f.k * p0) || mcpCause.group != ConstraintGroup::McpPipCoupling;
      s.set(p, y, dipDecides ? intraCause : (mcpDecides ? couplingCause : s.staticCause(p)));
      if (f.intra) {
        s.set(d, f.r * y, intraCause);
      } else {
        s.set(d, std::clamp(d0, s.lo[d], s.hi[d]), s.staticCause(d));
      }
    }
  }
}

// ---- Finger abduction (after flexion: its limits depend on the MCP flexion) ----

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

// ---- Twist and thumb ----

void clampToBox(HandState& s, std::size_t j) {
  const double v = s.isActive(j) ? s.activeValue : s.value(j);
  s.set(j, std::clamp(v, s.lo[j], s.hi[j]), s.staticCause(j));
}

void solveThumb(HandState& s) {
  const HandConstraintTables& t = s.tables;
  const std::size_t cmcFE = thumbIndex(ThumbDof::CmcFE), cmcAA = thumbIndex(ThumbDof::CmcAA),
                    mcpFE = thumbIndex(ThumbDof::McpFE), mcpAA = thumbIndex(ThumbDof::McpAA),
                    ipFE = thumbIndex(ThumbDof::IpFE);
  clampToBox(s, thumbIndex(ThumbDof::CmcTwist));
  if (!s.on(ConstraintGroup::Thumb)) {
    for (std::size_t j : {cmcFE, cmcAA, mcpFE, mcpAA, ipFE}) clampToBox(s, j);
    return;
  }
  const double ratio = t.cmcFlexionRatio, offset = t.cmcFlexionMcpOffset;
  const double abductionRatio = t.cmcAbductionRatio;
  const bool weak = s.options.thumbWeakA.has_value();
  const double a = weak ? static_cast<double>(*s.options.thumbWeakA) : 0.0;
  const auto follow = [&](double cmc) {
    return std::clamp(cmc / abductionRatio, s.lo[mcpAA], s.hi[mcpAA]);
  };

  // cmcFE >= ratio (mcpFE - offset) (or = with the equality form): the nearest point of that
  // half-plane (line) within both ranges. When the box alone already satisfies the bound, that is
  // the nearest point; otherwise the nearest point lies on the line.
  {
    double lo = s.lo[mcpFE], hi = s.hi[mcpFE];
    bool ignored = false;
    intersect(lo, hi, s.lo[cmcFE] / ratio + offset, s.hi[cmcFE] / ratio + offset, ignored);
    const double m0 = s.value(mcpFE), c0 = s.value(cmcFE);
    const bool equality = t.cmcFlexionEquality;
    const auto satisfies = [&](double m, double c) {
      return equality ? near(c, ratio * (m - offset))
                      : c >= ratio * (m - offset) - kFeasibilityTolerance;
    };
    const bool inRange =
        within(m0, s.lo[mcpFE], s.hi[mcpFE]) && within(c0, s.lo[cmcFE], s.hi[cmcFE]);
    const bool onLine = satisfies(m0, c0);
    // The bound form: the value the active joint (or the box) gives, if the bound then holds.
    bool boxed = false;
    if (!equality && !(inRange && onLine)) {
      double m = std::clamp(m0, s.lo[mcpFE], s.hi[mcpFE]);
      double c = std::clamp(c0, s.lo[cmcFE], s.hi[cmcFE]);
      if (s.isActive(mcpFE)) m = s.activeValue;
      if (s.isActive(cmcFE)) c = s.activeValue;
      if (satisfies(m, c)) {
        s.set(mcpFE, m, s.staticCause(mcpFE));
        s.set(cmcFE, c, s.staticCause(cmcFE));
        boxed = true;
      }
    }
    double u = 0.0;
    if (s.isActive(mcpFE)) {
      u = s.activeValue;
    } else if (s.isActive(cmcFE)) {
      u = s.activeValue / ratio + offset;
    } else {
      u = (s.w[mcpFE] * m0 + ratio * s.w[cmcFE] * (c0 + ratio * offset)) /
          (s.w[mcpFE] + ratio * ratio * s.w[cmcFE]);
    }
    u = std::clamp(u, lo, hi);
    if (!boxed && !(inRange && onLine)) {
      const Cause why{ConstraintGroup::Thumb, t.cmcFlexionRule, t.cmcFlexionSource};
      const bool activeMoved = s.isActive(mcpFE) || s.isActive(cmcFE);
      s.set(mcpFE, u, onLine && !activeMoved ? s.staticCause(mcpFE) : why);
      s.set(cmcFE, ratio * (u - offset), onLine && !activeMoved ? s.staticCause(cmcFE) : why);
    }
  }

  // mcpAA follows cmcAA (= ratio mcpAA) until the MCP reaches its limit; ipFE may follow mcpAA.
  {
    const double c0 = s.value(cmcAA), ma0 = s.value(mcpAA), ip0 = s.value(ipFE);
    const bool consistent = near(ma0, follow(c0)) && within(c0, s.lo[cmcAA], s.hi[cmcAA]) &&
                            within(ma0, s.lo[mcpAA], s.hi[mcpAA]);
    const bool ipConsistent = !weak || near(ip0, std::clamp(a * ma0, s.lo[ipFE], s.hi[ipFE]));
    if (consistent && ipConsistent && within(ip0, s.lo[ipFE], s.hi[ipFE])) return;
    double cmc = c0;
    if (s.isActive(cmcAA)) {
      cmc = s.activeValue;
    } else if (s.isActive(mcpAA) || (weak && a > 0.0 && s.isActive(ipFE))) {
      // The MCP value the user wants; at a saturated end any CMC beyond the end gives it, so the
      // CMC moves only as far as needed.
      const double wanted = s.isActive(mcpAA)
                                ? s.activeValue
                                : std::clamp(s.activeValue / a, s.lo[mcpAA], s.hi[mcpAA]);
      const double exact = wanted * abductionRatio;
      if (wanted >= s.hi[mcpAA]) {
        cmc = std::max(c0, exact);
      } else if (wanted <= s.lo[mcpAA]) {
        cmc = std::min(c0, exact);
      } else {
        cmc = exact;
      }
    }
    cmc = std::clamp(cmc, s.lo[cmcAA], s.hi[cmcAA]);
    const double mcp = follow(cmc);
    const Cause why{ConstraintGroup::Thumb, t.cmcAbductionRule, t.cmcAbductionSource};
    s.set(cmcAA, cmc, consistent || s.isActive(cmcAA) ? s.staticCause(cmcAA) : why);
    s.set(mcpAA, mcp,
          consistent && !s.isActive(cmcAA) && !s.isActive(mcpAA) ? s.staticCause(mcpAA) : why);
    if (weak) {
      const double ip = std::clamp(a * mcp, s.lo[ipFE], s.hi[ipFE]);
      s.set(ipFE, ip,
            ipConsistent && !s.isActive(ipFE)
                ? s.staticCause(ipFE)
                : Cause{ConstraintGroup::Thumb, t.ipWeakRule, t.ipWeakSource});
    } else {
      clampToBox(s, ipFE);
    }
  }
}

// ---- Thumb contacts of the hand's shape ----

// A declared contact holds while the thumb tip is this close to the finger tips (metres); closer
// contacts are left untouched, farther ones are restored to within kContactGoal. When the contact
// cannot be reached (the finger tips are beyond the thumb's natural configurations), the thumb
// takes the closest configuration the descent finds, but only if it is at least
// kContactMinimumGain closer than where the thumb was: a second solve of the result then changes
// nothing (solve(solve(x)) == solve(x)) instead of creeping on.
constexpr double kContactTolerance = 0.0005;
constexpr double kContactGoal = 0.0001;
constexpr double kContactMinimumGain = 0.0002;
constexpr int kContactIterations = 60;
// A descent stops when a step brings the thumb tip less than this much closer (metres).
constexpr double kContactMinimumStep = 1e-6;
// A restart this close (degrees, every contact joint) to the first descent's thumb stops.
constexpr double kContactSameBasin = 5.0;
constexpr std::string_view kContactSource = "handShape";
constexpr std::string_view kContactRule[kFingerCount] = {
    "thumb tip on the index tip (the hand shape's contact)",
    "thumb tip on the middle tip (the hand shape's contact)",
    "thumb tip on the ring tip (the hand shape's contact)",
    "thumb tip on the pinky tip (the hand shape's contact)"};

// The thumb joints the contact moves; the MCP abduction follows the CMC's (and the IP the MCP
// abduction with the weak constraint), so the thumb solve keeps them consistent.
constexpr ThumbDof kContactJoints[] = {ThumbDof::CmcFE, ThumbDof::CmcAA, ThumbDof::McpFE,
                                       ThumbDof::IpFE, ThumbDof::CmcTwist};
constexpr std::size_t kContactJointCount = std::size(kContactJoints);

// Where the descent starts again when it cannot reach the contact from the thumb the hand has
// (a thumb pushed to a joint limit, or far from any opposition): an opposed thumb, in the order
// of kContactJoints (cmcFE, cmcAA, mcpFE, ipFE, cmcTwist), degrees. It is a starting point only,
// projected by the thumb rules like every step; the result is the closer of the two descents.
// (With the Newton descent one opposed start finds what the earlier descent found from three:
// over 5000 disturbed and random hands none ended more than 0.14 mm farther from the contact.)
constexpr double kContactStarts[][kContactJointCount] = {{8.0, 24.0, 24.0, 30.0, 4.0}};

// Positions in kContactJoints.
constexpr std::size_t kPCmcFE = 0, kPCmcAA = 1, kPMcpFE = 2, kPIpFE = 3;

struct ContactProblem {
  HandState& s;
  std::span<const float> dofs;  // the whole posture; s.x points into it
  Side side;
  glm::vec3 targets[kFingerCount];  // the contacted finger tips, packed
  std::size_t targetCount = 0;

  // Sum of squared distances from `tip` to each contacted finger tip, and the largest; `sum` is
  // the sum of the residuals tip - target (the derivatives need only that: every contact has the
  // same tip, the thumb's).
  double error(const glm::vec3& tip, double& largest, double* sum = nullptr) const {
    double total = 0.0, worst = 0.0;
    double r[3] = {0.0, 0.0, 0.0};
    for (std::size_t t = 0; t < targetCount; ++t) {
      const double dx = static_cast<double>(tip.x) - targets[t].x,
                   dy = static_cast<double>(tip.y) - targets[t].y,
                   dz = static_cast<double>(tip.z) - targets[t].z;
      const double squared = dx * dx + dy * dy + dz * dz;
      total += squared;
      worst = std::max(worst, squared);
      r[0] += dx;
      r[1] += dy;
      r[2] += dz;
    }
    largest = std::sqrt(worst);
    if (sum != nullptr) std::copy_n(r, 3, sum);
    return total;
  }
  // The tip and its motion at the thumb the state holds, and the error there.
  double evaluate(ThumbChainMotion& at, double& largest) const {
    thumbChainMotion(dofs, side, at);
    return error(at.tip, largest);
  }
  // Writes the contact joints and projects the thumb onto its constraints.
  void apply(const double* p) {
    for (std::size_t i = 0; i < kContactJointCount; ++i) {
      const std::size_t j = thumbIndex(kContactJoints[i]);
      s.x[j] = static_cast<float>(std::clamp(p[i], s.lo[j], s.hi[j]));
    }
    const int active = s.active;
    s.active = -1;
    solveThumb(s);
    s.active = active;
  }
  void read(double* p) const {
    for (std::size_t i = 0; i < kContactJointCount; ++i)
      p[i] = s.value(thumbIndex(kContactJoints[i]));
  }
};

// Solves a delta = b for the joints `free` marks by Cholesky; the other joints get 0. False when
// the matrix is not positive definite on the free joints.
bool solveNormal(const double a[kContactJointCount][kContactJointCount], double* b,
                 const bool* free) {
  constexpr std::size_t n = kContactJointCount;
  double l[n][n] = {};
  for (std::size_t i = 0; i < n; ++i) {
    if (!free[i]) continue;
    for (std::size_t k = 0; k <= i; ++k) {
      if (!free[k]) continue;
      double sum = a[i][k];
      for (std::size_t m = 0; m < k; ++m) sum -= l[i][m] * l[k][m];
      if (k < i) {
        l[i][k] = sum / l[k][k];
      } else {
        if (!(sum > 0.0)) return false;
        l[i][i] = std::sqrt(sum);
      }
    }
  }
  double y[n] = {};
  for (std::size_t i = 0; i < n; ++i) {
    if (!free[i]) continue;
    double sum = b[i];
    for (std::size_t k = 0; k < i; ++k) sum -= l[i][k] * y[k];
    y[i] = sum / l[i][i];
  }
  for (std::size_t i = n; i-- > 0;) {
    if (!free[i]) {
      b[i] = 0.0;
      continue;
    }
    double sum = y[i];
    for (std::size_t k = i + 1; k < n; ++k) sum -= l[k][i] * b[k];
    b[i] = sum / l[i][i];
  }
  return true;
}

// The local model of the error (half the sum of squared distances) at the thumb the state holds,
// in the contact joints: gradient, Gauss-Newton part T JᵀJ (T contacts) and Hessian (that plus
// the exact second-order part Σr · d2 tip), from the chain's exact derivatives. The joints that
// follow (the MCP abduction follows the CMC's, with the weak constraint the IP follows the MCP
// abduction) are folded into the joint they follow.
struct ContactModel {
  static constexpr std::size_t n = kContactJointCount;
  double gradient[n];
  double gaussNewton[n][n];
  double hessian[n][n];
  bool ipFollows = false;
};

void buildContactModel(const HandState& s, const ContactProblem& problem,
                       const ThumbChainMotion& at, ContactModel& model) {
  constexpr std::size_t n = kContactJointCount;
  const HandConstraintTables& t = s.tables;
  const std::size_t cmcAA = thumbIndex(ThumbDof::CmcAA), mcpAA = thumbIndex(ThumbDof::McpAA),
                    ipFE = thumbIndex(ThumbDof::IpFE);
  double sum[3];
  double ignored = 0.0;
  problem.error(at.tip, ignored, sum);
  const glm::dvec3 r(sum[0], sum[1], sum[2]);
  const double contacts = static_cast<double>(problem.targetCount);

  // How each contact joint moves the thumb DOFs: its own DOF at rate 1, the CMC abduction also the
  // MCP abduction (while that is inside its range) and through it the IP with the weak constraint.
  const bool rules = s.on(ConstraintGroup::Thumb);
  const bool weak = rules && s.options.thumbWeakA.has_value();
  const double a = weak ? static_cast<double>(*s.options.thumbWeakA) : 0.0;
  model.ipFollows = weak;
  const double follow = s.value(cmcAA) / t.cmcAbductionRatio;
  const double mcpRate =
      rules && follow > s.lo[mcpAA] && follow < s.hi[mcpAA] ? 1.0 / t.cmcAbductionRatio : 0.0;
  const double ipValue = a * s.value(mcpAA);
  const double ipRate = weak && ipValue > s.lo[ipFE] && ipValue < s.hi[ipFE] ? a : 0.0;
  // Per rotation of the chain: the contact joint that drives it and at which rate.
  constexpr std::size_t kDriver[kThumbDofCount] = {kPCmcFE, kPCmcAA, 4, kPMcpFE, kPCmcAA, kPIpFE};
  static_assert(kContactJoints[4] == ThumbDof::CmcTwist &&
                kContactJoints[kPIpFE] == ThumbDof::IpFE);
  const std::size_t count = at.count;
  std::size_t driver[ThumbChainMotion::kMaxRotations];
  double rate[ThumbChainMotion::kMaxRotations];
  glm::dvec3 velocity[ThumbChainMotion::kMaxRotations], axis[ThumbChainMotion::kMaxRotations];
  glm::dvec3 jacobian[n] = {};
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t dof = at.dof[k];
    driver[k] = dof == ipFE && weak ? kPCmcAA : kDriver[dof];
    rate[k] = dof == mcpAA ? mcpRate : (dof == ipFE && weak ? mcpRate * ipRate : 1.0);
    velocity[k] = glm::dvec3(at.velocity[k]) * rate[k];  // by the driving joint
    axis[k] = glm::dvec3(at.axis[k]) * rate[k];
    jacobian[driver[k]] += velocity[k];
  }
  for (std::size_t i = 0; i < n; ++i) {
    model.gradient[i] = glm::dot(jacobian[i], r);
    for (std::size_t k = 0; k <= i; ++k) {
      const double value = contacts * glm::dot(jacobian[i], jacobian[k]);
      model.gaussNewton[i][k] = model.gaussNewton[k][i] = value;
      model.hessian[i][k] = model.hessian[k][i] = value;
    }
  }
  // r · (axis_k x velocity_l) = axis_k · (velocity_l x r), for rotation k before l (or k = l).
  for (std::size_t l = 0; l < count; ++l) {
    const glm::dvec3 u = glm::cross(velocity[l], r);
    for (std::size_t k = 0; k <= l; ++k) {
      const double value = glm::dot(axis[k], u);
      const std::size_t i = driver[k], j = driver[l];
      model.hessian[i][j] += value;
      if (k != l) model.hessian[j][i] += value;
    }
  }
}

// The step problem at the projected thumb `p`, as a projected Newton method: a joint at a limit
// that the descent direction (the negative gradient) pushes beyond it is held, and when the thumb
// is on its CMC-MCP flexion line and the descent direction would leave the allowed side, the step
// keeps to the line (the pair moves as one joint, the CMC at ratio times the MCP). The same for
// every damping tried at this thumb.
struct ContactStepProblem {
  static constexpr std::size_t n = kContactJointCount;
  double hessian[n][n];
  double gaussNewton[n][n];
  double rhs[n];        // the negative gradient
  double lo[n], hi[n];  // each joint's range, from p (the MCP's on the line includes the CMC's)
  bool held[n];
  bool line = false;
  double ratio = 0.0;  // on the line: CMC flexion per degree of MCP flexion
};

void prepareContactStep(const HandState& s, const double* p, const ContactModel& model,
                        ContactStepProblem& step) {
  const HandConstraintTables& t = s.tables;
  constexpr std::size_t n = kContactJointCount;
  const bool rules = s.on(ConstraintGroup::Thumb);
  const double ratio = t.cmcFlexionRatio, offset = t.cmcFlexionMcpOffset;
  const std::size_t cmcFE = thumbIndex(ThumbDof::CmcFE), mcpFE = thumbIndex(ThumbDof::McpFE);
  const std::size_t m = kPMcpFE, c = kPCmcFE;
  const double* g = model.gradient;
  const auto pushedOut = [&](std::size_t i, double gradient) {
    return (p[i] <= step.lo[i] + 1e-6 && gradient > 0.0) ||
           (p[i] >= step.hi[i] - 1e-6 && gradient < 0.0);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = thumbIndex(kContactJoints[i]);
    step.lo[i] = s.lo[j];
    step.hi[i] = s.hi[j];
    step.held[i] = pushedOut(i, g[i]);
    step.rhs[i] = -g[i];
    for (std::size_t k = 0; k < n; ++k) {
      step.hessian[i][k] = model.hessian[i][k];
      step.gaussNewton[i][k] = model.gaussNewton[i][k];
    }
  }
  step.held[kPIpFE] = step.held[kPIpFE] || model.ipFollows;
  // On the line c = ratio (m - offset) (always with the equality form).
  const bool onLine = rules && (t.cmcFlexionEquality || p[c] - ratio * (p[m] - offset) <= 1e-3);
  step.line = rules && t.cmcFlexionEquality;
  step.ratio = ratio;
  if (onLine && !step.line) {
    if (step.held[c]) {
      step.held[m] = step.held[m] || g[m] < 0.0;  // the line bounds the MCP alone
    } else if (-g[c] + ratio * g[m] < 0.0) {
      step.line = true;
    }
  }
  if (step.line) {
    // The MCP's row and column take in the CMC's.
    for (double(*a)[n] : {step.hessian, step.gaussNewton}) {
      const double mm = a[m][m] + 2.0 * ratio * a[m][c] + ratio * ratio * a[c][c];
      for (std::size_t k = 0; k < n; ++k) {
        a[m][k] += ratio * a[c][k];
        a[k][m] = a[m][k];
      }
      a[m][m] = mm;
    }
    step.rhs[m] -= ratio * g[c];
    step.lo[m] = std::max(s.lo[mcpFE], s.lo[cmcFE] / ratio + offset);
    step.hi[m] = std::min(s.hi[mcpFE], s.hi[cmcFE] / ratio + offset);
    step.held[m] = pushedOut(m, -step.rhs[m]);
    step.held[c] = true;
  }
}

// One damped Newton step (Levenberg-Marquardt on the exact Hessian; Gauss-Newton where that is
// not positive definite). A joint the step takes past its limit stops at the limit and the others
// are solved again with it there; the trial is then projected by the thumb solve.
void contactStep(const ContactStepProblem& step, const double* p, double lambda, double* delta) {
  constexpr std::size_t n = kContactJointCount;
  bool free[n];
  for (std::size_t i = 0; i < n; ++i) free[i] = !step.held[i];
  double a[n][n];
  bool newton = true;
  const auto load = [&] {
    for (std::size_t i = 0; i < n; ++i) {
      std::copy_n(newton ? step.hessian[i] : step.gaussNewton[i], n, a[i]);
      a[i][i] += lambda * (step.gaussNewton[i][i] + 1e-9);
    }
  };
  load();
  double fixed[n] = {};  // the step of each joint that is not free
  for (std::size_t pass = 0; pass <= n; ++pass) {
    bool solved = false;
    while (!solved) {
      for (std::size_t i = 0; i < n; ++i) {
        delta[i] = step.rhs[i];
        for (std::size_t k = 0; k < n; ++k) delta[i] -= a[i][k] * fixed[k];
      }
      solved = solveNormal(a, delta, free);
      if (!solved && !newton) break;  // cannot happen: damped Gauss-Newton is positive definite
      if (!solved) {
        newton = false;
        load();
      }
    }
    bool clamped = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!free[i]) continue;
      const double target = p[i] + delta[i];
      if (target < step.lo[i] || target > step.hi[i]) {
        fixed[i] = std::clamp(target, step.lo[i], step.hi[i]) - p[i];
        free[i] = false;
        clamped = true;
      }
    }
    if (!clamped) break;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!free[i]) delta[i] = fixed[i];
  }
  if (step.line) delta[kPCmcFE] = step.ratio * delta[kPMcpFE];
}

// A damped Newton descent from the thumb `p` holds, on the exact derivatives of the thumb tip
// (the thumb chain's forward kinematics only), every trial projected by the thumb rules and
// static limits. Leaves the best thumb in `p` and in the state, and returns its error (sum of
// squares) and largest distance.
double descend(ContactProblem& problem, double* p, double& largest,
               const ThumbChainMotion* start = nullptr, const double* found = nullptr) {
  HandState& s = problem.s;
  ThumbChainMotion at, trial;
  double error = 0.0;
  if (start != nullptr) {  // the thumb the state holds, already projected and evaluated
    at = *start;
    problem.read(p);
    error = problem.error(at.tip, largest);
  } else {
    problem.apply(p);
    problem.read(p);
    error = problem.evaluate(at, largest);
  }
  float thumb[kThumbDofCount];  // the accepted thumb, to come back to after a rejected trial
  std::copy_n(s.x, kThumbDofCount, thumb);
  double lambda = 1e-3;
  for (int iteration = 0; iteration < kContactIterations && largest > kContactGoal; ++iteration) {
    ContactModel model;
    buildContactModel(s, problem, at, model);
    ContactStepProblem step;
    prepareContactStep(s, p, model, step);
    bool improved = false;
    double gain = 0.0;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      double delta[kContactJointCount];
      contactStep(step, p, lambda, delta);
      // What the model expects the first step to gain (half the error), by either model (the
      // Gauss-Newton part alone where the exact one is not convex): a step that would bring the
      // tip less than kContactMinimumStep closer is not worth taking, the descent has converged.
      // (A step that stops a joint at its limit may not be a descent by the model; that one is
      // tried, and the damping shortens it.)
      if (attempt == 0) {
        double expected = 0.0, expectedGaussNewton = 0.0;
        for (std::size_t i = 0; i < kContactJointCount; ++i) {
          double hd = 0.0, nd = 0.0;
          for (std::size_t k = 0; k < kContactJointCount; ++k) {
            hd += model.hessian[i][k] * delta[k];
            nd += model.gaussNewton[i][k] * delta[k];
          }
          expected -= delta[i] * (model.gradient[i] + 0.5 * hd);
          expectedGaussNewton -= delta[i] * (model.gradient[i] + 0.5 * nd);
        }
        const double gainExpected = std::max(expected, expectedGaussNewton);
        if (gainExpected >= 0.0 && gainExpected < kContactMinimumStep * std::sqrt(error)) break;
      }
      double q[kContactJointCount];
      for (std::size_t i = 0; i < kContactJointCount; ++i) q[i] = p[i] + delta[i];
      problem.apply(q);
      double qLargest = 0.0;
      const double qError = problem.evaluate(trial, qLargest);
      if (qError < error) {
        problem.read(p);
        std::copy_n(s.x, kThumbDofCount, thumb);
        gain = std::sqrt(error) - std::sqrt(qError);
        error = qError;
        largest = qLargest;
        at = trial;
        lambda = std::max(lambda / 8.0, 1e-9);
        improved = true;
      } else {
        lambda *= 8.0;
      }
    }
    std::copy_n(thumb, kThumbDofCount, s.x);
    // Stop when no step helps, or when the distance shrinks by less than a micrometre a step
    // (unreachable contacts converge to the closest thumb; reachable ones are done at the goal).
    if (!improved || gain < kContactMinimumStep) break;
    // A restart that comes within kContactSameBasin of every joint of the thumb the first
    // descent found goes where that one went.
    if (found != nullptr) {
      double apart = 0.0;
      for (std::size_t i = 0; i < kContactJointCount; ++i)
        apart = std::max(apart, std::abs(p[i] - found[i]));
      if (apart < kContactSameBasin) break;
    }
  }
  return error;
}

// Moves the thumb along its natural configurations (the thumb group's rules and the static limits
// stay satisfied after every step) until its tip is back on the contacted finger tips. The descent
// starts from the thumb the hand has; when that does not reach the contact, from the opposed
// start too, keeping the closer result. The fingers do not move; nothing is allocated.
void keepThumbContacts(HandState& s, const HandSolveInput& input) {
  const unsigned fingers = input.thumbContacts & kAllThumbContacts;
  ContactProblem problem{s, input.dofs, input.side, {}, 0};
  fingerTips(input.dofs, input.side, fingers, problem.targets);
  problem.targetCount = static_cast<std::size_t>(std::popcount(fingers));
  ThumbChainMotion current;
  double startLargest = 0.0;
  problem.evaluate(current, startLargest);
  if (startLargest <= kContactTolerance) return;

  float before[kThumbDofCount];
  std::copy_n(s.x, kThumbDofCount, before);

  double best[kContactJointCount];
  double bestLargest = 0.0;
  double bestError = descend(problem, best, bestLargest, &current);
  for (const auto& start : kContactStarts) {
    if (bestLargest <= kContactTolerance) break;
    double p[kContactJointCount];
    std::copy_n(start, kContactJointCount, p);
    std::copy_n(before, kThumbDofCount, s.x);  // the joints a start does not set
    double largest = 0.0;
    const double error = descend(problem, p, largest, nullptr, best);
    if (error < bestError) {
      std::copy_n(p, kContactJointCount, best);
      bestError = error;
      bestLargest = largest;
    }
  }
  std::copy_n(before, kThumbDofCount, s.x);
  if (bestLargest > kContactTolerance && startLargest - bestLargest < kContactMinimumGain) return;
  problem.apply(best);
  const Cause why{ConstraintGroup::Thumb, kContactRule[std::countr_zero(fingers)], kContactSource};
  for (std::size_t j = 0; j < kThumbDofCount; ++j) {
    if (s.x[j] != before[j]) s.cause[j] = why;
  }
}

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
    const std::size_t first = index(handFirstDof(side));
    job.active = active && index(*active) >= first && index(*active) < first + kHandDofCount
                     ? active
                     : std::nullopt;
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
    const std::size_t first = index(handFirstDof(side));
    job.active = active && index(*active) >= first && index(*active) < first + kHandDofCount
                     ? active
                     : std::nullopt;
    job.thumbContacts = posture.thumbContacts[sideIndex(side)];
    job.Run();
  }
  if (posture.dofs != original) posture.computed.valid = false;
  return true;
}

}  // namespace signwright
