// The thumb contacts of the hand's shape: a damped Newton descent of the thumb, along its natural
// configurations, back onto the contacted finger tips.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <span>
#include <string_view>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "constraints/hand_chain.hpp"
#include "constraints/hand_state.hpp"

namespace signwright::detail {
namespace {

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

}  // namespace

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

}  // namespace signwright::detail
