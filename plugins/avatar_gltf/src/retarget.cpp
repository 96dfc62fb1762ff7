#include "retarget.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "signwright/kernel/forward_kinematics.hpp"

namespace signwright::avatar {
namespace {

using J = CanonicalJoint;

glm::vec3 position(const glm::mat4& m) {
  return glm::vec3(m[3]);
}

// The shortest rotation taking direction `from` onto direction `to`.
glm::quat between(glm::vec3 from, glm::vec3 to) {
  from = glm::normalize(from);
  to = glm::normalize(to);
  const float d = glm::dot(from, to);
  if (d > 1.0f - 1e-7f) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  if (d < -1.0f + 1e-7f) {
    glm::vec3 axis = glm::cross(glm::vec3(1, 0, 0), from);
    if (glm::length(axis) < 1e-3f) axis = glm::cross(glm::vec3(0, 1, 0), from);
    return glm::angleAxis(3.14159265358979f, glm::normalize(axis));
  }
  const glm::vec3 c = glm::cross(from, to);
  return glm::normalize(glm::quat(1.0f + d, c.x, c.y, c.z));
}

// The limb joints whose rest direction (to `aim`) is aligned onto the avatar's, with their aims.
struct Aim {
  SideJoint joint, aim;
};
constexpr Aim kSideAims[] = {
    {SideJoint::Shoulder, SideJoint::Elbow},      {SideJoint::Elbow, SideJoint::Wrist},
    {SideJoint::Wrist, SideJoint::MiddleMCP},     {SideJoint::ThumbCMC, SideJoint::ThumbMCP},
    {SideJoint::ThumbMCP, SideJoint::ThumbIP},    {SideJoint::ThumbIP, SideJoint::ThumbTip},
    {SideJoint::IndexMCP, SideJoint::IndexPIP},   {SideJoint::IndexPIP, SideJoint::IndexDIP},
    {SideJoint::IndexDIP, SideJoint::IndexTip},   {SideJoint::MiddleMCP, SideJoint::MiddlePIP},
    {SideJoint::MiddlePIP, SideJoint::MiddleDIP}, {SideJoint::MiddleDIP, SideJoint::MiddleTip},
    {SideJoint::RingMCP, SideJoint::RingPIP},     {SideJoint::RingPIP, SideJoint::RingDIP},
    {SideJoint::RingDIP, SideJoint::RingTip},     {SideJoint::PinkyMCP, SideJoint::PinkyPIP},
    {SideJoint::PinkyPIP, SideJoint::PinkyDIP},   {SideJoint::PinkyDIP, SideJoint::PinkyTip},
};
constexpr std::pair<J, J> kLegAims[] = {{J::rHip, J::rKnee},   {J::rKnee, J::rAnkle},
                                        {J::rAnkle, J::rToes}, {J::lHip, J::lKnee},
                                        {J::lKnee, J::lAnkle}, {J::lAnkle, J::lToes}};

void canonicalWorld(std::span<const float> dofs, bool root, std::span<glm::mat4> out) {
  ForwardKinematicsJob job;
  job.skeleton = &canonicalSkeleton();
  job.dofs = dofs;
  job.world = out;
  job.applyRootTransform = root;
  job.Run();
}

}  // namespace

glm::quat rotationOf(const glm::mat4& m) {
  glm::mat3 r(m);
  for (int c = 0; c < 3; ++c) {
    const float length = glm::length(r[c]);
    if (length > 0.0f) r[c] /= length;
  }
  return glm::normalize(glm::quat_cast(r));
}

Retarget::Retarget(const plugin::BodySkeleton& skeleton, const HumanoidMap& map) {
  const std::size_t count = skeleton.joints.size();
  parents_.resize(count);
  rest_.resize(count);
  for (std::size_t j = 0; j < count; ++j) {
    parents_[j] = skeleton.joints[j].parent;
    rest_[j] = skeleton.joints[j].rest;
  }
  std::vector<glm::mat4> avatar(count);
  world(rest_, avatar);
  std::array<float, kDofCount> zero{};
  std::array<glm::mat4, kCanonicalJointCount> canonical;
  canonicalWorld(zero, false, canonical);
  for (std::size_t c = 0; c < kCanonicalJointCount; ++c) {
    canonicalRestInverse_[c] = glm::inverse(rotationOf(canonical[c]));
  }

  // S: the canonical rest aligned onto the avatar's, per canonical joint (identity for the
  // trunk, the head and the collars, which keep the avatar's own rest).
  std::array<glm::quat, kCanonicalJointCount> align;
  align.fill(glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  const auto names = canonicalSkeleton().parents();
  auto mapped = [&](J j) { return map.joint[index(j)]; };
  auto alignLimb = [&](J joint, J aim) {
    const int parent = names[index(joint)];
    const glm::quat inherited =
        parent < 0 ? glm::quat(1, 0, 0, 0) : align[static_cast<std::size_t>(parent)];
    glm::quat s = inherited;
    if (mapped(joint) >= 0 && mapped(aim) >= 0) {
      const glm::vec3 dc = position(canonical[index(aim)]) - position(canonical[index(joint)]);
      const glm::vec3 da = position(avatar[static_cast<std::size_t>(mapped(aim))]) -
                           position(avatar[static_cast<std::size_t>(mapped(joint))]);
      if (glm::length(dc) > 1e-6f && glm::length(da) > 1e-6f)
        s = between(inherited * dc, da) * inherited;
      // The hand also turns about its length so that its knuckles lie as the avatar's do.
      const bool wrist = joint == sideJoint(Side::Right, SideJoint::Wrist) ||
                         joint == sideJoint(Side::Left, SideJoint::Wrist);
      const Side side =
          joint == sideJoint(Side::Right, SideJoint::Wrist) ? Side::Right : Side::Left;
      const J index = sideJoint(side, SideJoint::IndexMCP),
              pinky = sideJoint(side, SideJoint::PinkyMCP);
      if (wrist && mapped(index) >= 0 && mapped(pinky) >= 0 && glm::length(da) > 1e-6f) {
        const glm::vec3 axis = glm::normalize(da);
        auto flat = [&](glm::vec3 v) { return v - glm::dot(v, axis) * axis; };
        const glm::vec3 lc = flat(s * (position(canonical[signwright::index(index)]) -
                                       position(canonical[signwright::index(pinky)])));
        const glm::vec3 la = flat(position(avatar[static_cast<std::size_t>(mapped(index))]) -
                                  position(avatar[static_cast<std::size_t>(mapped(pinky))]));
        if (glm::length(lc) > 1e-6f && glm::length(la) > 1e-6f) s = between(lc, la) * s;
      }
    }
    align[index(joint)] = s;
  };
  for (Side side : {Side::Right, Side::Left}) {
    for (const Aim& a : kSideAims) alignLimb(sideJoint(side, a.joint), sideJoint(side, a.aim));
  }
  for (const auto& [joint, aim] : kLegAims) alignLimb(joint, aim);

  canonicalOf_.assign(count, -1);
  offset_.assign(count, glm::quat(1, 0, 0, 0));
  for (std::size_t c = 0; c < kCanonicalJointCount; ++c) {
    const int j = map.joint[c];
    if (j < 0) continue;
    canonicalOf_[static_cast<std::size_t>(j)] = static_cast<int>(c);
    offset_[static_cast<std::size_t>(j)] =
        glm::inverse(align[c]) * rotationOf(avatar[static_cast<std::size_t>(j)]);
  }

  for (Side side : {Side::Right, Side::Left}) {
    const std::size_t s = side == Side::Right ? 0 : 1;
    ArmIk& arm = arms_[s];
    arm.shoulder = sideJoint(side, SideJoint::Shoulder);
    arm.elbow = sideJoint(side, SideJoint::Elbow);
    arm.wrist = sideJoint(side, SideJoint::Wrist);
    arm.palm = sideJoint(side, SideJoint::PalmCenter);
    arm.upper = mapped(arm.shoulder);
    arm.lower = mapped(arm.elbow);
    arm.hand = mapped(arm.wrist);
    auto at = [&](int j) { return position(avatar[static_cast<std::size_t>(j)]); };
    auto atC = [&](J j) { return position(canonical[index(j)]); };
    const float avatarArm =
        glm::length(at(arm.lower) - at(arm.upper)) + glm::length(at(arm.hand) - at(arm.lower));
    const float canonicalArm = glm::length(atC(arm.elbow) - atC(arm.shoulder)) +
                               glm::length(atC(arm.wrist) - atC(arm.elbow));
    armScale_[s] = canonicalArm > 0.0f && avatarArm > 0.0f ? avatarArm / canonicalArm : 1.0f;
    const int middle = mapped(sideJoint(side, SideJoint::MiddleMCP));
    handScale_[s] = armScale_[s];
    if (middle >= 0) {
      const float a = glm::length(at(middle) - at(arm.hand));
      const float c = glm::length(atC(sideJoint(side, SideJoint::MiddleMCP)) - atC(arm.wrist));
      if (a > 0.0f && c > 0.0f) handScale_[s] = a / c;
    }
    // At a pose the hand's world rotation is D * S^-1 * A; the palm's offset from the wrist is
    // then handScale * D * (the canonical rest offset), the canonical offset at that pose scaled.
    palmLocal_[s] = glm::inverse(rotationOf(avatar[static_cast<std::size_t>(arm.hand)])) *
                    align[index(arm.wrist)] * (handScale_[s] * (atC(arm.palm) - atC(arm.wrist)));
  }
}

void Retarget::world(std::span<const plugin::JointTransform> local,
                     std::span<glm::mat4> out) const {
  for (std::size_t j = 0; j < parents_.size(); ++j) {
    const glm::mat4 m = plugin::jointMatrix(local[j]);
    out[j] = parents_[j] < 0 ? m : out[static_cast<std::size_t>(parents_[j])] * m;
  }
}

glm::vec3 Retarget::palmCentre(Side side, std::span<const glm::mat4> world) const {
  const std::size_t s = side == Side::Right ? 0 : 1;
  const glm::mat4& hand = world[static_cast<std::size_t>(arms_[s].hand)];
  return position(hand) + rotationOf(hand) * palmLocal_[s];
}

void Retarget::pose(const Posture& posture, std::span<plugin::JointTransform> local) const {
  std::array<glm::mat4, kCanonicalJointCount> canonical;
  canonicalWorld(posture.dofs, true, canonical);
  const glm::mat4 body = bodyToWorld(posture);
  const glm::quat bodyRotation = rotationOf(body);
  std::vector<glm::mat4> world(parents_.size());
  std::vector<glm::quat> desired(parents_.size(), glm::quat(1, 0, 0, 0));
  for (std::size_t j = 0; j < parents_.size(); ++j) {
    plugin::JointTransform t = rest_[j];
    const int parent = parents_[j];
    if (parent < 0) {
      t.translation = glm::vec3(body * glm::vec4(t.translation, 1.0f));
      t.rotation = bodyRotation * t.rotation;
    }
    if (const int c = canonicalOf_[j]; c >= 0) {
      const auto cc = static_cast<std::size_t>(c);
      desired[j] = rotationOf(canonical[cc]) * canonicalRestInverse_[cc] * offset_[j];
      const glm::quat parentRotation =
          parent < 0 ? glm::quat(1, 0, 0, 0) : rotationOf(world[static_cast<std::size_t>(parent)]);
      t.rotation = glm::normalize(glm::inverse(parentRotation) * desired[j]);
    }
    local[j] = t;
    const glm::mat4 m = plugin::jointMatrix(t);
    world[j] = parent < 0 ? m : world[static_cast<std::size_t>(parent)] * m;
  }
  for (std::size_t s = 0; s < 2; ++s) {
    solveArm(arms_[s], armScale_[s], handScale_[s], canonical, desired, local, world);
  }
}

void Retarget::solveArm(const ArmIk& arm, float scale, float handScale,
                        std::span<const glm::mat4> canonical, std::span<const glm::quat> handWorld,
                        std::span<plugin::JointTransform> local,
                        std::vector<glm::mat4>& world) const {
  auto at = [&](int j) { return position(world[static_cast<std::size_t>(j)]); };
  auto atC = [&](J j) { return position(canonical[index(j)]); };
  const auto upper = static_cast<std::size_t>(arm.upper),
             lower = static_cast<std::size_t>(arm.lower), hand = static_cast<std::size_t>(arm.hand);
  const glm::vec3 shoulder = at(arm.upper), elbow = at(arm.lower), wrist = at(arm.hand);
  const glm::vec3 palmTarget = shoulder + scale * (atC(arm.palm) - atC(arm.shoulder));
  const glm::vec3 wristTarget = palmTarget - handScale * (atC(arm.palm) - atC(arm.wrist));
  const float a = glm::length(elbow - shoulder), b = glm::length(wrist - elbow);
  const glm::vec3 toTarget = wristTarget - shoulder;
  if (!(a > 1e-6f && b > 1e-6f && glm::length(toTarget) > 1e-6f)) return;
  const float reach = std::clamp(glm::length(toTarget), std::abs(a - b), a + b);
  // The elbow: bend (about the arm's plane, else the canonical elbow's flexion axis) until the
  // wrist is `reach` from the shoulder.
  const glm::vec3 e = elbow - shoulder, f = wrist - elbow;
  glm::vec3 axis = glm::cross(e, f);
  if (glm::length(axis) < 1e-4f * a * b)
    axis = rotationOf(canonical[index(arm.elbow)]) * glm::vec3(-1, 0, 0);
  axis = glm::normalize(axis);
  const float interior = std::acos(std::clamp(glm::dot(-e, f) / (a * b), -1.0f, 1.0f));
  const float wanted =
      std::acos(std::clamp((a * a + b * b - reach * reach) / (2.0f * a * b), -1.0f, 1.0f));
  const glm::quat bend = glm::angleAxis(interior - wanted, axis);
  const glm::vec3 bentWrist = elbow + bend * f;
  // The shoulder: the shortest turn taking the bent wrist onto the target.
  const glm::quat swing = between(bentWrist - shoulder, toTarget);
  const glm::quat upperWorld = swing * rotationOf(world[upper]);
  const glm::quat lowerWorld = swing * bend * rotationOf(world[lower]);
  auto setWorldRotation = [&](std::size_t j, glm::quat rotation) {
    const int parent = parents_[j];
    const glm::quat parentRotation =
        parent < 0 ? glm::quat(1, 0, 0, 0) : rotationOf(world[static_cast<std::size_t>(parent)]);
    local[j].rotation = glm::normalize(glm::inverse(parentRotation) * rotation);
    this->world(local, world);
  };
  setWorldRotation(upper, upperWorld);
  setWorldRotation(lower, lowerWorld);
  setWorldRotation(hand, handWorld[hand]);
}

}  // namespace signwright::avatar
