#pragma once
// A body model in a posture, on the CPU: the body model's local joint transforms are chained into
// world matrices, the facial morph targets are added in the bind pose, and every vertex is skinned
// with dual quaternions (linear blending of the joints' rigid motions as unit dual quaternions,
// Kavan et al. 2008, "Geometric skinning with approximate dual quaternion blending"), which keeps
// the volume of a bent finger, elbow or wrist where linear matrix blending would pinch it.
// Vertices carried by one joint alone take that joint's matrix directly.
//
// The level of detail is fetched from the body model once and kept until the model, its selected
// variant or the level changes; posing allocates nothing after the first time, and posing again
// in the posture last posed (another view of the same frame) does nothing.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::render {

class PosedBody {
 public:
  struct Mesh {
    std::vector<glm::vec3> positions;        // world, metres
    std::vector<glm::vec3> normals;          // unit
    glm::vec3 minimum{0.0f}, maximum{0.0f};  // world-space bounds of the positions
  };

  // Poses `model` at `level` for `posture`. The first call for a model, variant or level fetches
  // and checks the level of detail (which may take the model a while to generate).
  Status pose(const plugin::BodyModel& model, std::size_t level, const Posture& posture);
  // The same with each mesh from its own level (`meshLevels`: one per mesh of the model's
  // levels, which must have the same meshes), with that level's morph targets for it.
  Status pose(const plugin::BodyModel& model, std::span<const std::size_t> meshLevels,
              const Posture& posture);

  // The level of detail last posed (meshes in the model's order, with colours and indices).
  const plugin::LevelOfDetail& level() const { return *level_; }
  std::span<const Mesh> meshes() const { return meshes_; }
  std::span<const glm::mat4> jointWorld() const { return world_; }
  // Index of the skeleton joint named `name`, -1 when absent.
  int findJoint(std::string_view name) const;
  // Increases every time the level of detail is fetched anew (GPU buffers follow it).
  std::uint64_t generation() const { return generation_; }
  // World-space bounds of the posed meshes.
  glm::vec3 minimum() const { return minimum_; }
  glm::vec3 maximum() const { return maximum_; }

 private:
  // `levels`: one level for every mesh, or one per mesh.
  Status fetch(const plugin::BodyModel& model, std::span<const std::size_t> levels);

  const plugin::BodyModel* model_ = nullptr;
  std::string variant_;
  std::vector<std::size_t> levels_;  // as fetch() took them
  std::uint64_t generation_ = 0;
  std::shared_ptr<const plugin::LevelOfDetail> level_;
  std::vector<int> parents_;
  std::vector<std::string> jointNames_;
  std::vector<glm::mat4> inverseBind_;
  std::vector<plugin::JointTransform> local_;
  std::vector<glm::mat4> world_;
  std::vector<glm::mat4> skin_;
  std::vector<float> dualQuaternions_;  // 8 per joint: real (x, y, z, w), dual (x, y, z, w)
  std::vector<float> morphWeights_;
  std::vector<Mesh> meshes_;
  std::vector<glm::vec3> morphedPositions_;
  std::vector<glm::vec3> morphedNormals_;
  glm::vec3 minimum_{0.0f}, maximum_{0.0f};
  Posture last_;
  bool posed_ = false;  // the meshes hold `last_`, posed on the current level
};

}  // namespace signwright::render
