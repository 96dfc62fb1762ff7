#include "avatar_test_support.hpp"

#include <map>
#include <memory>
#include <mutex>

#include <gtest/gtest.h>

#include "signwright/kernel/arm_ik.hpp"
#include "signwright/kernel/forward_kinematics.hpp"

namespace signwright::test {

avatar::GeneratedAvatar& generatedAvatar(std::string_view character) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<avatar::GeneratedAvatar>, std::less<>> avatars;
  std::lock_guard lock(mutex);
  auto found = avatars.find(character);
  if (found != avatars.end()) return *found->second;
  avatar::GeneratedAvatarOptions options;
  options.character = std::string(character);
  auto made = avatar::GeneratedAvatar::create(options);
  if (!made.ok()) {
    ADD_FAILURE() << made.error().message;
    std::abort();
  }
  return *avatars.emplace(std::string(character), std::move(made).value()).first->second;
}

std::size_t meshIndex(const plugin::LevelOfDetail& level, std::string_view name) {
  for (std::size_t m = 0; m < level.meshes.size(); ++m) {
    if (level.meshes[m].name == name) return m;
  }
  ADD_FAILURE() << "no mesh " << name;
  return 0;
}

int jointIndex(const plugin::BodySkeleton& skeleton, std::string_view name) {
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    if (skeleton.joints[j].name == name) return static_cast<int>(j);
  }
  ADD_FAILURE() << "no joint " << name;
  return 0;
}

std::uint16_t dominantJoint(const plugin::SkinnedMesh& mesh, std::size_t v) {
  const glm::vec4 w = mesh.weights[v];
  int best = 0;
  for (int k = 1; k < 4; ++k) {
    if (w[k] > w[best]) best = k;
  }
  return mesh.joints[v][static_cast<std::size_t>(best)];
}

Posture armAt(glm::vec3 palm, glm::vec3 normal, glm::vec3 fingers, Side side) {
  Posture posture = Posture::neutral();
  ArmIkJob job;
  job.side = side;
  job.palmTarget = palm;
  job.palmNormal = glm::normalize(normal);
  job.fingerDirection = glm::normalize(fingers);
  job.posture = &posture;
  EXPECT_TRUE(job.Run());
  fillComputedFields(posture);
  return posture;
}

}  // namespace signwright::test
