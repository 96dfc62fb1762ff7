#include "signwright/export/export_common.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace signwright::exporting {

Result<PosedSkeleton> PosedSkeleton::of(const plugin::BodyModel& model) {
  auto skeleton = model.skeleton();
  if (!skeleton.ok()) return skeleton.error();
  PosedSkeleton posed;
  posed.model_ = &model;
  posed.skeleton_ = std::move(skeleton).value();
  for (const plugin::BodyJoint& joint : posed.skeleton_.joints)
    posed.parents_.push_back(joint.parent);
  posed.local_.resize(posed.skeleton_.joints.size());
  posed.world_.resize(posed.skeleton_.joints.size());
  return posed;
}

Status PosedSkeleton::pose(const Posture& posture) {
  if (Status posed = model_->pose(posture, local_); !posed.ok()) return posed;
  plugin::worldMatrices(parents_, local_, world_);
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
