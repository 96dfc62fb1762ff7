#include "constraints/hand_chain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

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
  for (int j = parents[joint(SideJoint::ThumbTip)]; j >= 0;
       j = parents[static_cast<std::size_t>(j)])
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

// A chain flattened for the hot path: each joint's rest transform and rotations, root first; the
// first joint's rest transform (from the digits' common ancestor) is the chain's fixed start.
constexpr std::size_t kMaxChainJoints = 8;
struct FlatRotation {
  std::uint16_t dof;        // global DOF index
  std::uint8_t axis, a, b;  // the axis and the plane it turns (a -> b)
  float scale;              // sign * degrees to radians
};
struct FlatJoint {
  float rotation[3][3];  // rest rotation, columns
  float translation[3];
  bool identity;
  std::uint8_t rotationCount;
  FlatRotation rotations[Skeleton::kMaxRotationsPerJoint];
};
struct FlatChain {
  std::array<FlatJoint, kMaxChainJoints> joints{};
  std::size_t count = 0;
};
struct FlatChains {
  FlatChain thumb;
  std::array<FlatChain, 4> finger;
  std::size_t thumbFirstDof = 0;  // global index of the side's first thumb DOF
};

// A joint's rest transform: the rotation's columns and the translation.
void copyRestTransform(const Skeleton& skeleton, std::size_t j, FlatJoint& joint) {
  const auto rest = skeleton.rest();
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) joint.rotation[c][r] = rest[j].m[c * 3 + r];
    joint.translation[c] = rest[j].m[9 + c];
  }
  joint.identity = skeleton.restRotationIsIdentity()[j] != 0;
}

// A joint's rotations, each with the plane it turns and its scale to radians.
void copyRotations(const Skeleton& skeleton, std::size_t j, FlatJoint& joint) {
  const auto begin = skeleton.rotationBegin();
  const auto rotations = skeleton.rotations();
  joint.rotationCount = static_cast<std::uint8_t>(begin[j + 1] - begin[j]);
  for (std::size_t k = 0; k < joint.rotationCount; ++k) {
    const Skeleton::PackedRotation rot = rotations[begin[j] + k];
    joint.rotations[k] = {rot.dof, rot.axis, static_cast<std::uint8_t>((rot.axis + 1) % 3),
                          static_cast<std::uint8_t>((rot.axis + 2) % 3),
                          static_cast<float>(rot.sign) * kDegToRad};
  }
}

FlatChain flatten(const std::vector<std::size_t>& path) {
  const Skeleton& skeleton = canonicalSkeleton();
  FlatChain chain;
  // The canonical skeleton's digit chains are four or five joints long; a longer one is a bug.
  if (path.size() > kMaxChainJoints) std::abort();
  for (std::size_t j : path) {
    FlatJoint& joint = chain.joints[chain.count++];
    copyRestTransform(skeleton, j, joint);
    copyRotations(skeleton, j, joint);
  }
  return chain;
}

FlatChains buildFlatChains(Side side) {
  const Chains chains = buildChains(side);
  FlatChains flat;
  flat.thumb = flatten(chains.thumb);
  for (std::size_t f = 0; f < 4; ++f) flat.finger[f] = flatten(chains.finger[f]);
  flat.thumbFirstDof = index(handFirstDof(side));
  std::size_t thumbRotations = 0;
  for (std::size_t i = 0; i < flat.thumb.count; ++i)
    thumbRotations += flat.thumb.joints[i].rotationCount;
  if (thumbRotations > ThumbChainMotion::kMaxRotations) std::abort();  // six on the canonical body
  return flat;
}

const FlatChains& chains(Side side) {
  static const FlatChains right = buildFlatChains(Side::Right);
  static const FlatChains left = buildFlatChains(Side::Left);
  return side == Side::Right ? right : left;
}

// Walks the chain with a 3x4 affine (three rotation columns and a translation). With `motion`
// set, records every rotation of a thumb DOF (rotations of other DOFs, if a chain had any, are
// constants here).
template <bool kMotion>
glm::vec3 walk(const FlatChain& chain, std::span<const float> dofs, ThumbChainMotion* motion,
               std::size_t thumbFirst) {
  float column[3][3] = {}, origin[3] = {};
  float centres[ThumbChainMotion::kMaxRotations][3];
  std::size_t recorded = 0;
  for (std::size_t i = 0; i < chain.count; ++i) {
    const FlatJoint& joint = chain.joints[i];
    const float* t = joint.translation;
    if (i == 0) {  // from the common ancestor's frame: the rest transform itself
      for (int r = 0; r < 3; ++r) {
        origin[r] = t[r];
        for (int c = 0; c < 3; ++c) column[c][r] = joint.rotation[c][r];
      }
    } else {
      for (int r = 0; r < 3; ++r)
        origin[r] += column[0][r] * t[0] + column[1][r] * t[1] + column[2][r] * t[2];
      if (!joint.identity) {
        float turned[3][3];
        for (int c = 0; c < 3; ++c) {
          const float* q = joint.rotation[c];
          for (int r = 0; r < 3; ++r)
            turned[c][r] = column[0][r] * q[0] + column[1][r] * q[1] + column[2][r] * q[2];
        }
        std::copy_n(&turned[0][0], 9, &column[0][0]);
      }
    }
    for (std::size_t k = 0; k < joint.rotationCount; ++k) {
      const FlatRotation& rot = joint.rotations[k];
      const float angle = rot.scale * dofs[rot.dof];
      const float s = std::sin(angle), c = std::cos(angle);
      if constexpr (kMotion) {
        if (rot.dof >= thumbFirst && rot.dof < thumbFirst + kThumbDofCount &&
            recorded < ThumbChainMotion::kMaxRotations) {
          const float* w = column[rot.axis];
          motion->axis[recorded] = glm::vec3(w[0], w[1], w[2]) * rot.scale;
          motion->dof[recorded] = static_cast<std::uint8_t>(rot.dof - thumbFirst);
          std::copy_n(origin, 3, centres[recorded]);
          ++recorded;
        }
      }
      float* ca = column[rot.a];
      float* cb = column[rot.b];
      for (int r = 0; r < 3; ++r) {
        const float x = ca[r], y = cb[r];
        ca[r] = x * c + y * s;
        cb[r] = y * c - x * s;
      }
    }
  }
  const glm::vec3 tip(origin[0], origin[1], origin[2]);
  if constexpr (kMotion) {
    motion->tip = tip;
    motion->count = recorded;
    for (std::size_t k = 0; k < recorded; ++k) {
      const glm::vec3 arm = tip - glm::vec3(centres[k][0], centres[k][1], centres[k][2]);
      const glm::vec3& w = motion->axis[k];
      motion->velocity[k] = glm::vec3(w.y * arm.z - w.z * arm.y, w.z * arm.x - w.x * arm.z,
                                      w.x * arm.y - w.y * arm.x);
    }
  }
  return tip;
}

}  // namespace

DigitTips digitTips(std::span<const float> dofs, Side side, unsigned fingers) {
  const FlatChains& c = chains(side);
  DigitTips tips;
  tips.thumb = walk<false>(c.thumb, dofs, nullptr, 0);
  for (std::size_t f = 0; f < 4; ++f) {
    if ((fingers >> f) & 1u) tips.finger[f] = walk<false>(c.finger[f], dofs, nullptr, 0);
  }
  return tips;
}

void fingerTips(std::span<const float> dofs, Side side, unsigned fingers, glm::vec3* out) {
  const FlatChains& c = chains(side);
  for (std::size_t f = 0; f < 4; ++f) {
    if ((fingers >> f) & 1u) *out++ = walk<false>(c.finger[f], dofs, nullptr, 0);
  }
}

glm::vec3 thumbTip(std::span<const float> dofs, Side side) {
  return walk<false>(chains(side).thumb, dofs, nullptr, 0);
}

void thumbChainMotion(std::span<const float> dofs, Side side, ThumbChainMotion& out) {
  const FlatChains& c = chains(side);
  walk<true>(c.thumb, dofs, &out, c.thumbFirstDof);
}

}  // namespace signwright::detail
