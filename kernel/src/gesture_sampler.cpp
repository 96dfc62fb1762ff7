#include "signwright/kernel/gesture_sampler.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/euler_angles.hpp>

namespace signwright {

namespace {

constexpr float kDegToRad = 3.14159265358979323846f / 180.0f;
constexpr float kRadToDeg = 180.0f / 3.14159265358979323846f;

glm::quat orientationQuat(const Posture& posture) {
  const glm::vec3 o = posture.orientation() * kDegToRad;
  return glm::quat_cast(glm::eulerAngleYXZ(o.y, o.x, o.z));
}

}  // namespace

Result<GestureTrack> GestureTrack::build(const Gesture& gesture) {
  if (Status valid = validateGesture(gesture); !valid) return valid.error();
  GestureTrack track;
  track.interpolation_ = gesture.interpolation;
  const std::size_t n = gesture.keyframes.size();
  track.times_.resize(n);
  track.values_.resize(n * kDofCount);
  track.tangents_.assign(n * kDofCount, 0.0f);
  track.orientations_.resize(n);
  track.keyframes_ = gesture.keyframes;
  for (std::size_t k = 0; k < n; ++k) {
    track.times_[k] = gesture.keyframes[k].time;
    std::copy(gesture.keyframes[k].posture.dofs.begin(), gesture.keyframes[k].posture.dofs.end(),
              track.values_.begin() + static_cast<std::ptrdiff_t>(k * kDofCount));
    glm::quat q = orientationQuat(gesture.keyframes[k].posture);
    // Keep neighbouring quaternions in one hemisphere so slerp goes the shorter way.
    if (k > 0 && glm::dot(q, track.orientations_[k - 1]) < 0.0f) q = -q;
    track.orientations_[k] = q;
  }
  // Fritsch-Butland tangents: zero where the secants change sign or one is flat (holds), a
  // weighted harmonic mean otherwise; zero at both ends. This keeps each segment monotone.
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double h0 = track.times_[k] - track.times_[k - 1];
    const double h1 = track.times_[k + 1] - track.times_[k];
    for (std::size_t d = 0; d < kDofCount; ++d) {
      const double d0 =
          (track.values_[k * kDofCount + d] - track.values_[(k - 1) * kDofCount + d]) / h0;
      const double d1 =
          (track.values_[(k + 1) * kDofCount + d] - track.values_[k * kDofCount + d]) / h1;
      double m = 0.0;
      if (d0 * d1 > 0.0) m = 3.0 * (h0 + h1) / ((2.0 * h1 + h0) / d0 + (h1 + 2.0 * h0) / d1);
      track.tangents_[k * kDofCount + d] = static_cast<float>(m);
    }
  }
  return track;
}

namespace {

// Every sample's last steps: the hand constraints, then the hands kept apart.
void finish(const GestureSampleJob& job, Posture& out) {
  if (job.applyConstraints)
    solvePosture(out, job.constraintOptions ? *job.constraintOptions : HandConstraintOptions{});
  if (job.collisions != nullptr) job.collisions->clear();
  if (!job.keepHandsApart || deepestOverlap(out) <= KeepApartOptions{}.tolerance) return;
  std::vector<CollisionMove> moves = keepApart(out);
  if (job.collisions != nullptr) *job.collisions = std::move(moves);
}

}  // namespace

bool GestureSampleJob::Validate() const {
  return track != nullptr && output != nullptr && track->keyCount() > 0 && std::isfinite(time);
}

bool GestureSampleJob::Run() const {
  if (!Validate()) return false;
  const GestureTrack& t = *track;
  const auto times = t.times();
  const std::size_t n = t.keyCount();
  Posture& out = *output;
  if (n == 1 || time <= times.front() || time >= times.back()) {
    const std::size_t key = (n == 1 || time <= times.front()) ? 0 : n - 1;
    const Keyframe& keyframe = t.keyframe(key);
    std::copy_n(t.values(key), kDofCount, out.dofs.begin());
    out.fields = keyframe.posture.fields;
    out.constraintsOff = keyframe.posture.constraintsOff;
    out.thumbContacts = keyframe.posture.thumbContacts;
    out.computed.valid = false;
    finish(*this, out);
    return true;
  }
  // Segment [k, k+1] with times[k] <= time < times[k+1].
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), time) - times.begin()) -
      1;
  const double h = times[k + 1] - times[k];
  const double u = (time - times[k]) / h;
  const float* a = t.values(k);
  const float* b = t.values(k + 1);
  if (t.interpolation() == Interpolation::Linear) {
    const float w = static_cast<float>(u);
    for (std::size_t d = 0; d < kDofCount; ++d) out.dofs[d] = a[d] + (b[d] - a[d]) * w;
  } else {
    const double u2 = u * u, u3 = u2 * u;
    const float h00 = static_cast<float>(2 * u3 - 3 * u2 + 1);
    const float h10 = static_cast<float>((u3 - 2 * u2 + u) * h);
    const float h01 = static_cast<float>(-2 * u3 + 3 * u2);
    const float h11 = static_cast<float>((u3 - u2) * h);
    const float* ma = t.tangents(k);
    const float* mb = t.tangents(k + 1);
    for (std::size_t d = 0; d < kDofCount; ++d)
      out.dofs[d] = h00 * a[d] + h10 * ma[d] + h01 * b[d] + h11 * mb[d];
  }
  // Whole-body orientation: slerp, eased like a smooth DOF between holds.
  {
    const double s = t.interpolation() == Interpolation::Linear ? u : u * u * (3.0 - 2.0 * u);
    const glm::quat q = glm::slerp(t.orientation(k), t.orientation(k + 1), static_cast<float>(s));
    float y = 0, x = 0, z = 0;
    glm::extractEulerAngleYXZ(glm::mat4_cast(q), y, x, z);
    out.dofs[index(Dof::orientation_x)] = x * kRadToDeg;
    out.dofs[index(Dof::orientation_y)] = y * kRadToDeg;
    out.dofs[index(Dof::orientation_z)] = z * kRadToDeg;
  }
  const Keyframe& before = t.keyframe(k);
  out.fields = before.posture.fields;
  out.constraintsOff = before.posture.constraintsOff;
  // A contact holds through an in-between when both keys declare it (a hold, a movement of the
  // arm with one hand shape, or two shapes that share it); between shapes that do not share it the
  // thumb moves freely.
  const Keyframe& after = t.keyframe(k + 1);
  for (std::size_t side = 0; side < 2; ++side) {
    out.thumbContacts[side] = static_cast<ThumbContacts>(before.posture.thumbContacts[side] &
                                                         after.posture.thumbContacts[side]);
  }
  out.computed.valid = false;
  finish(*this, out);
  return true;
}

Posture sampleGesture(const GestureTrack& track, double time,
                      std::vector<CollisionMove>* collisions) {
  Posture posture = Posture::neutral();
  GestureSampleJob job{&track, time, &posture};
  job.collisions = collisions;
  job.Run();
  return posture;
}

}  // namespace signwright
