#pragma once
// The hand constraint solver's working state and its parts, run in this order by runHandSolve
// (hand_constraint_solver.cpp): finger flexion, finger abduction, twist and thumb rules, and the
// thumb contacts of the hand's shape.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "constraints/hand_solver_internal.hpp"

namespace signwright::detail {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Local indices inside a hand block.
constexpr std::size_t thumbIndex(ThumbDof joint) {
  return static_cast<std::size_t>(joint);
}
constexpr std::size_t fingerIndex(std::size_t finger, FingerDof joint) {
  return kThumbDofCount + finger * kFingerDofCount + static_cast<std::size_t>(joint);
}

inline bool near(double a, double b) {
  return std::abs(a - b) <= kFeasibilityTolerance;
}
inline bool within(double value, double lo, double hi) {
  return value >= lo - kFeasibilityTolerance && value <= hi + kFeasibilityTolerance;
}

// Intersects [lo, hi] with [lo2, hi2]; when they do not meet, the first box wins at its end
// nearest to the second (and `relaxed` is set).
inline void intersect(double& lo, double& hi, double lo2, double hi2, bool& relaxed) {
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

// Clamps joint j (the active one from its value) into its box: the static limits alone.
inline void clampToBox(HandState& s, std::size_t j) {
  const double v = s.isActive(j) ? s.activeValue : s.value(j);
  s.set(j, std::clamp(v, s.lo[j], s.hi[j]), s.staticCause(j));
}

// MCP, PIP and DIP flexion of the four fingers (finger_flexion.cpp).
void solveFlexion(HandState& s, HandConstraintContext* context);
// Finger abduction, after flexion: its limits depend on the MCP flexion (finger_abduction.cpp).
void solveAbduction(HandState& s, HandConstraintContext* context);
// The thumb's twist, flexion and abduction rules (thumb_rules.cpp).
void solveThumb(HandState& s);
// The hand shape's thumb contacts, after the thumb rules (thumb_contacts.cpp).
void keepThumbContacts(HandState& s, const HandSolveInput& input);

}  // namespace signwright::detail
