#include "constraints/hand_chain.hpp"

#include <cmath>
#include <vector>

#include <glm/mat4x4.hpp>

#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/skeleton.hpp"

namespace signwright::detail {

namespace {

constexpr float kDegToRad = 3.14159265358979323846f / 180.0f;

// The joints from just below the digits' common ancestor down to each tip, root first.
struct Chains {
  std::vector<std::size_t> thumb;
  std::array<std::vector<std::size_t>, 4> finger;
};

std::vector<std::size_t> pathFromAncestor(const Skeleton& skeleton, std::size_t tip,
                                          std::size_t ancestor) {
  std::vector<std::size_t> path;
  const auto parents = skeleton.parents();
  for (int j = static_cast<int>(tip); j >= 0 && static_cast<std::size_t>(j) != ancestor;
       j = parents[static_cast<std::size_t>(j)]) {
    path.insert(path.begin(), static_cast<std::size_t>(j));
  }
  return path;
}

Chains buildChains(Side side) {
  const Skeleton& skeleton = canonicalSkeleton();
  const auto joint = [&](SideJoint j) { return index(sideJoint(side, j)); };
  // The lowest joint that is an ancestor of every tip.
  const auto parents = skeleton.parents();
  const SideJoint tips[5] = {SideJoint::ThumbTip, SideJoint::IndexTip, SideJoint::MiddleTip,
                             SideJoint::RingTip, SideJoint::PinkyTip};
  std::vector<std::size_t> candidates;  // ancestors of the thumb tip, nearest first
  for (int j = parents[joint(SideJoint::ThumbTip)]; j >= 0; j = parents[static_cast<std::size_t>(j)])
    candidates.push_back(static_cast<std::size_t>(j));
  std::size_t common = candidates.back();
  for (std::size_t candidate : candidates) {
    bool ancestorOfAll = true;
    for (SideJoint tip : tips) {
      bool found = false;
      for (int j = static_cast<int>(joint(tip)); j >= 0; j = parents[static_cast<std::size_t>(j)])
        found = found || static_cast<std::size_t>(j) == candidate;
      ancestorOfAll = ancestorOfAll && found;
    }
    if (ancestorOfAll) {
      common = candidate;
      break;
    }
  }
  Chains chains;
  chains.thumb = pathFromAncestor(skeleton, joint(SideJoint::ThumbTip), common);
  for (std::size_t f = 0; f < 4; ++f)
    chains.finger[f] = pathFromAncestor(skeleton, joint(tips[f + 1]), common);
  return chains;
}

const Chains& chains(Side side) {
  static const Chains right = buildChains(Side::Right);
  static const Chains left = buildChains(Side::Left);
  return side == Side::Right ? right : left;
}

glm::vec3 tipOf(const std::vector<std::size_t>& chain, std::span<const float> dofs) {
  const Skeleton& skeleton = canonicalSkeleton();
  const auto rest = skeleton.rest();
  const auto begin = skeleton.rotationBegin();
  const auto rotations = skeleton.rotations();
  glm::mat4 m(1.0f);
  for (std::size_t j : chain) {
    const float* r = rest[j].m;
    const glm::mat4 local(r[0], r[1], r[2], 0.0f, r[3], r[4], r[5], 0.0f, r[6], r[7], r[8], 0.0f,
                          r[9], r[10], r[11], 1.0f);
    m = m * local;
    for (std::size_t k = begin[j]; k < begin[j + 1]; ++k) {
      const Skeleton::PackedRotation rot = rotations[k];
      const float angle = static_cast<float>(rot.sign) * dofs[rot.dof] * kDegToRad;
      const float s = std::sin(angle), c = std::cos(angle);
      glm::mat4 turn(1.0f);
      const int a = (rot.axis + 1) % 3, b = (rot.axis + 2) % 3;  // the plane it turns
      turn[a][a] = c;
      turn[a][b] = s;
      turn[b][a] = -s;
      turn[b][b] = c;
      m = m * turn;
    }
  }
  return glm::vec3(m[3]);
}

}  // namespace

DigitTips digitTips(std::span<const float> dofs, Side side, unsigned fingers) {
  const Chains& c = chains(side);
  DigitTips tips;
  tips.thumb = tipOf(c.thumb, dofs);
  for (std::size_t f = 0; f < 4; ++f) {
    if ((fingers >> f) & 1u) tips.finger[f] = tipOf(c.finger[f], dofs);
  }
  return tips;
}

glm::vec3 thumbTip(std::span<const float> dofs, Side side) {
  return tipOf(chains(side).thumb, dofs);
}

}  // namespace signwright::detail
