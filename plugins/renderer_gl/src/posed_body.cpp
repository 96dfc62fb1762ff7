#include "signwright/renderer_gl/posed_body.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace signwright::render {
namespace {

// The rigid motion of a skin matrix as a unit dual quaternion: real part r (the rotation) and
// dual part d = 1/2 (0, t) r.
void toDualQuaternion(const glm::mat4& m, float* out) {
  glm::mat3 rotation(m);
  // Skin matrices of a scaled skeleton are not rigid: take the rotation of the polar part.
  for (int c = 0; c < 3; ++c) rotation[c] = glm::normalize(rotation[c]);
  const glm::quat r = glm::normalize(glm::quat_cast(rotation));
  const glm::vec3 t(m[3]);
  const glm::quat d = glm::quat(0.0f, t.x, t.y, t.z) * r * 0.5f;
  out[0] = r.x;
  out[1] = r.y;
  out[2] = r.z;
  out[3] = r.w;
  out[4] = d.x;
  out[5] = d.y;
  out[6] = d.z;
  out[7] = d.w;
}

}  // namespace

int PosedBody::findJoint(std::string_view name) const {
  for (std::size_t j = 0; j < jointNames_.size(); ++j) {
    if (jointNames_[j] == name) return static_cast<int>(j);
  }
  return -1;
}

Status PosedBody::fetch(const plugin::BodyModel& model, std::span<const std::size_t> levels) {
  auto skeleton = model.skeleton();
  if (!skeleton.ok()) return skeleton.error();
  auto level = model.levelOfDetail(levels.front());
  if (!level.ok()) return level.error();
  if (levels.size() > 1) {
    if (levels.size() != level->meshes.size()) {
      return Error{std::to_string(levels.size()) + " levels of detail for " +
                   std::to_string(level->meshes.size()) + " meshes"};
    }
    // Each mesh from its level, with that level's morph targets for it.
    std::vector<plugin::MorphTarget> targets;
    for (plugin::MorphTarget& target : level->morphTargets) {
      if (levels[target.mesh] == levels.front()) targets.push_back(std::move(target));
    }
    for (std::size_t m = 1; m < levels.size(); ++m) {
      if (levels[m] == levels.front()) continue;
      auto other = model.levelOfDetail(levels[m]);
      if (!other.ok()) return other.error();
      if (other->meshes.size() != level->meshes.size() ||
          other->meshes[m].name != level->meshes[m].name) {
        return Error{"levels of detail " + std::to_string(levels.front()) + " and " +
                     std::to_string(levels[m]) + " do not have the same meshes"};
      }
      level->meshes[m] = std::move(other->meshes[m]);
      for (plugin::MorphTarget& target : other->morphTargets) {
        if (target.mesh == m) targets.push_back(std::move(target));
      }
    }
    level->morphTargets = std::move(targets);
  }
  const std::size_t joints = skeleton->joints.size();
  parents_.resize(joints);
  jointNames_.resize(joints);
  inverseBind_.resize(joints);
  for (std::size_t j = 0; j < joints; ++j) {
    parents_[j] = skeleton->joints[j].parent;
    jointNames_[j] = skeleton->joints[j].name;
    inverseBind_[j] = skeleton->joints[j].inverseBind;
  }
  local_.resize(joints);
  world_.resize(joints);
  skin_.resize(joints);
  dualQuaternions_.resize(joints * 8);
  level_ = std::make_shared<const plugin::LevelOfDetail>(std::move(level).value());
  morphWeights_.resize(model.morphTargetNames().size());
  meshes_.resize(level_->meshes.size());
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    meshes_[m].positions.resize(level_->meshes[m].positions.size());
    meshes_[m].normals.resize(level_->meshes[m].positions.size());
  }
  model_ = &model;
  variant_ = model.selectedVariant();
  levels_.assign(levels.begin(), levels.end());
  ++generation_;
  return {};
}

Status PosedBody::pose(const plugin::BodyModel& model, std::size_t levelIndex,
                       const Posture& posture) {
  return pose(model, std::span<const std::size_t>(&levelIndex, 1), posture);
}

Status PosedBody::pose(const plugin::BodyModel& model, std::span<const std::size_t> meshLevels,
                       const Posture& posture) {
  if (meshLevels.empty()) return Error{"no level of detail to pose"};
  // One level for all meshes is one level, however it is given.
  if (std::all_of(meshLevels.begin(), meshLevels.end(),
                  [&](std::size_t l) { return l == meshLevels.front(); })) {
    meshLevels = meshLevels.first(1);
  }
  if (model_ != &model ||
      !std::equal(levels_.begin(), levels_.end(), meshLevels.begin(), meshLevels.end()) ||
      !level_ || variant_ != model.selectedVariant() || local_.size() != model.jointCount()) {
    posed_ = false;
    if (Status fetched = fetch(model, meshLevels); !fetched) return fetched;
  }
  if (posed_ && last_.sameValues(posture)) return {};
  posed_ = false;
  if (Status posed = model.pose(posture, local_); !posed) return posed;
  plugin::worldMatrices(parents_, local_, world_);
  for (std::size_t j = 0; j < local_.size(); ++j) {
    skin_[j] = world_[j] * inverseBind_[j];
    toDualQuaternion(skin_[j], &dualQuaternions_[j * 8]);
  }
  if (Status weighted = model.morphWeights(posture, morphWeights_); !weighted) return weighted;

  // Names of the morph targets -> weights: the level lists targets by name.
  const std::vector<std::string> names = model.morphTargetNames();
  minimum_ = glm::vec3(1e9f);
  maximum_ = glm::vec3(-1e9f);
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    const plugin::SkinnedMesh& source = level_->meshes[m];
    Mesh& out = meshes_[m];
    const std::size_t count = source.positions.size();
    // Bind-pose positions with the morph targets of this mesh added.
    const glm::vec3* positions = source.positions.data();
    const glm::vec3* normals = source.normals.data();
    bool morphed = false;
    for (const plugin::MorphTarget& target : level_->morphTargets) {
      if (target.mesh != m) continue;
      const auto name = std::find(names.begin(), names.end(), target.name);
      if (name == names.end()) continue;
      const float w = morphWeights_[static_cast<std::size_t>(name - names.begin())];
      if (w <= 0.0f) continue;
      if (!morphed) {
        morphedPositions_.assign(source.positions.begin(), source.positions.end());
        morphedNormals_.assign(source.normals.begin(), source.normals.end());
        morphed = true;
      }
      for (std::size_t i = 0; i < target.vertices.size(); ++i) {
        const std::uint32_t v = target.vertices[i];
        morphedPositions_[v] += w * target.positionDeltas[i];
        if (!target.normalDeltas.empty()) morphedNormals_[v] += w * target.normalDeltas[i];
      }
    }
    if (morphed) {
      positions = morphedPositions_.data();
      normals = morphedNormals_.data();
    }
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (std::size_t v = 0; v < count; ++v) {
      const auto& joints = source.joints[v];
      const glm::vec4 w = source.weights[v];
      glm::vec3 p, n;
      if (w.x >= 0.9999f) {
        const glm::mat4& s = skin_[joints[0]];
        p = glm::vec3(s * glm::vec4(positions[v], 1.0f));
        n = glm::mat3(s) * normals[v];
      } else {
        const float* q0 = &dualQuaternions_[static_cast<std::size_t>(joints[0]) * 8];
        float r[4] = {0, 0, 0, 0}, d[4] = {0, 0, 0, 0};
        for (int k = 0; k < 4; ++k) {
          float wk = w[k];
          if (wk <= 0.0f) continue;
          const float* q = &dualQuaternions_[static_cast<std::size_t>(joints[k]) * 8];
          // Antipodal quaternions describe the same rotation: blend along the shorter way.
          if (q[0] * q0[0] + q[1] * q0[1] + q[2] * q0[2] + q[3] * q0[3] < 0.0f) wk = -wk;
          for (int c = 0; c < 4; ++c) {
            r[c] += wk * q[c];
            d[c] += wk * q[4 + c];
          }
        }
        const float norm = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
        const float inv = 1.0f / norm;
        const glm::vec3 rv(r[0] * inv, r[1] * inv, r[2] * inv);
        const float rw = r[3] * inv;
        const glm::vec3 dv(d[0] * inv, d[1] * inv, d[2] * inv);
        const float dw = d[3] * inv;
        auto rotate = [&](glm::vec3 x) {
          return x + 2.0f * glm::cross(rv, glm::cross(rv, x) + rw * x);
        };
        // Translation of the blended motion: 2 (d * conj(r)).xyz.
        const glm::vec3 t = 2.0f * (rw * dv - dw * rv + glm::cross(rv, dv));
        p = rotate(positions[v]) + t;
        n = rotate(normals[v]);
      }
      out.positions[v] = p;
      const float length = glm::length(n);
      out.normals[v] = length > 1e-12f ? n / length : glm::vec3(0, 1, 0);
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    out.minimum = lo;
    out.maximum = hi;
    if (count > 0) {
      minimum_ = glm::min(minimum_, lo);
      maximum_ = glm::max(maximum_, hi);
    }
  }
  last_ = posture;
  posed_ = true;
  return {};
}

}  // namespace signwright::render
