#pragma once
// Sampling a gesture at any time. The authoring Gesture is built once into a GestureTrack (flat,
// key-major arrays with precomputed tangents); GestureSampleJob reads it (ozz-style: Validate()
// and Run(), no allocation in Run).
//
// Per-DOF interpolation is linear or smooth. Smooth is a monotone cubic Hermite spline
// (Fritsch-Butland tangents): C1, never overshooting the keys, with zero slope at holds (equal
// neighbouring keys) and at the ends, so motion eases in and out of holds. The whole-body
// orientation is interpolated as a quaternion (slerp, the shorter way round). Integer fields step:
// each takes the value of the keyframe at or before the time. Every sample then passes through
// the hand constraint solver, and its hands are kept out of each other and out of the body
// (body_collision.hpp).

#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "signwright/kernel/body_collision.hpp"
#include "signwright/kernel/gesture.hpp"
#include "signwright/kernel/hand_constraint_solver.hpp"

namespace signwright {

class GestureTrack {
 public:
  // The gesture must be valid (validateGesture).
  static Result<GestureTrack> build(const Gesture& gesture);

  std::size_t keyCount() const { return times_.size(); }
  std::span<const double> times() const { return times_; }
  Interpolation interpolation() const { return interpolation_; }
  const float* values(std::size_t key) const { return &values_[key * kDofCount]; }
  const float* tangents(std::size_t key) const {
    return &tangents_[key * kDofCount];
  }  // units per second
  const glm::quat& orientation(std::size_t key) const { return orientations_[key]; }
  const Keyframe& keyframe(std::size_t key) const { return keyframes_[key]; }
  double startTime() const { return times_.front(); }
  double endTime() const { return times_.back(); }

 private:
  Interpolation interpolation_ = Interpolation::Smooth;
  std::vector<double> times_;
  std::vector<float> values_;
  std::vector<float> tangents_;
  std::vector<glm::quat> orientations_;
  std::vector<Keyframe> keyframes_;  // fields and constraint switches, stepped
};

struct GestureSampleJob {
  const GestureTrack* track = nullptr;  // required, not owned
  double time = 0.0;                    // seconds; clamped to the track's range
  Posture* output = nullptr;            // required; receives the sampled posture
  // Every sample passes through the hand constraint solver (solvePosture) so that no in-between
  // hand is unnatural; the groups a keyframe switched off stay off in its in-betweens, and a thumb
  // contact both neighbouring keys declare holds in every in-between.
  bool applyConstraints = true;
  const HandConstraintOptions* constraintOptions = nullptr;  // optional, not owned; null: defaults
  // Then the hands are kept out of each other, the other forearm, the head and the torso
  // (keepApart); `collisions`, when given, receives where a hand was moved and why. (Run
  // allocates only when a hand is moved.)
  bool keepHandsApart = true;
  std::vector<CollisionMove>* collisions = nullptr;  // optional, not owned

  bool Validate() const;
  bool Run() const;
};

// Samples at `time` (convenience wrapper around GestureSampleJob); `collisions`, when given,
// receives the moves that kept the hands apart.
Posture sampleGesture(const GestureTrack& track, double time,
                      std::vector<CollisionMove>* collisions = nullptr);

}  // namespace signwright
