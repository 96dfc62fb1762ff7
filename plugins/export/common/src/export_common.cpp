#include "signwright/export/export_common.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace signwright::exporting {

glm::mat4 jointMatrix(const plugin::JointTransform& transform) {
  glm::mat4 m = glm::mat4_cast(transform.rotation);
  m[0] *= transform.scale.x;
  m[1] *= transform.scale.y;
  m[2] *= transform.scale.z;
  m[3] = glm::vec4(transform.translation, 1.0f);
  return m;
}

void worldMatrices(const plugin::BodySkeleton& skeleton,
                   std::span<const plugin::JointTransform> local, std::span<glm::mat4> world) {
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const glm::mat4 m = jointMatrix(local[j]);
    const int parent = skeleton.joints[j].parent;
    world[j] = parent < 0 ? m : world[static_cast<std::size_t>(parent)] * m;
  }
}

Result<PosedSkeleton> PosedSkeleton::of(const plugin::BodyModel& model) {
  auto skeleton = model.skeleton();
  if (!skeleton.ok()) return skeleton.error();
  PosedSkeleton posed;
  posed.model_ = &model;
  posed.skeleton_ = std::move(skeleton).value();
  posed.local_.resize(posed.skeleton_.joints.size());
  posed.world_.resize(posed.skeleton_.joints.size());
  return posed;
}

Status PosedSkeleton::pose(const Posture& posture) {
  if (Status posed = model_->pose(posture, local_); !posed.ok()) return posed;
  worldMatrices(skeleton_, local_, world_);
  return {};
}

int PosedSkeleton::find(std::string_view name) const {
  for (std::size_t j = 0; j < skeleton_.joints.size(); ++j) {
    if (skeleton_.joints[j].name == name) return static_cast<int>(j);
  }
  return -1;
}

Status writeWholeFile(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Error{path.string() + ": cannot be written (" + std::strerror(errno) + ")"};
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) return Error{path.string() + ": writing failed (" + std::strerror(errno) + ")"};
  return {};
}

}  // namespace signwright::exporting
