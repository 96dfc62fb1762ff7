#pragma once
// What the exporter plugins share: an avatar's joints in a posture (world matrices, from the
// body model's own local transforms), and files written whole.

#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>

#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::exporting {

// A body model posed: its skeleton once, then local transforms and world matrices per posture.
class PosedSkeleton {
 public:
  static Result<PosedSkeleton> of(const plugin::BodyModel& model);

  const plugin::BodySkeleton& skeleton() const { return skeleton_; }
  // Poses the model; local() and world() answer this posture's transforms until the next call.
  Status pose(const Posture& posture);
  std::span<const plugin::JointTransform> local() const { return local_; }
  std::span<const glm::mat4> world() const { return world_; }
  int find(std::string_view name) const;  // -1 when absent

 private:
  const plugin::BodyModel* model_ = nullptr;
  plugin::BodySkeleton skeleton_;
  std::vector<int> parents_;
  std::vector<plugin::JointTransform> local_;
  std::vector<glm::mat4> world_;
};

// Writes `bytes` to `path` (created or truncated); fails naming the path and the reason.
Status writeWholeFile(const std::filesystem::path& path, std::string_view bytes);

}  // namespace signwright::exporting
