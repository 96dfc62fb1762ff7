#pragma once
// An avatar from a file: a body model (signwright::plugin::BodyModel) read from a glTF 2.0 file
// (.glb, .gltf) or a VRM file (.vrm, VRM 0.x or 1.0), its humanoid bones found (the VRM humanoid
// map, else Mixamo / Ready Player Me / Signwright names, else common rig names) and every
// canonical posture retargeted onto them from the file's own rest pose and proportions.
// docs/avatars.md describes what is kept; plugins/avatar_gltf/README.md how.

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::avatar {

struct GltfAvatarOptions {
  GltfAvatarOptions(std::string file_ = {}) : file(std::move(file_)) {}
  std::string file;  // .glb, .gltf or .vrm
  // Where the coarser levels of detail are cached (signwright/kernel/plugin/mesh_cache.hpp):
  // empty for the default folder, "none" for no cache, or a folder.
  std::string cacheDirectory;
};

// Which file format the avatar came from and how its bones were found.
enum class BoneMapSource { Vrm0, Vrm1, Names };

class GltfAvatar final : public plugin::BodyModel {
 public:
  // Reads and checks the file. Fails with the reason when it cannot be read, is not glTF 2.0, has
  // no skinned mesh, or is not a humanoid (no hips, head, upper arm, forearm or hand of a side).
  static Result<std::unique_ptr<GltfAvatar>> create(const GltfAvatarOptions& options);
  ~GltfAvatar() override;

  BoneMapSource boneMapSource() const;
  // The avatar's joint standing for a canonical joint, or -1 when the file has none.
  int jointFor(CanonicalJoint canonical) const;
  // The canonical parts the avatar has no bone for ("left thumb", "neck", "jaw", ...).
  const std::vector<std::string>& missingParts() const;
  // The retargeting's scale of the canonical arm onto the avatar's (shoulder to wrist).
  float armScale(Side side) const;
  // The avatar's palm centre, model space, for the joints' world matrices of a pose.
  glm::vec3 palmCentre(Side side, std::span<const glm::mat4> world) const;
  // The face (data/face_map.json): the facial feature channels the file has no way to show, the
  // map's source each other channel is shown by ("vrm1", "arkit", "generated", ...; "" when
  // lacking), the file's VRM expressions (VRM 1.0 names) and its lookAt type ("bone",
  // "expression", "" for none).
  const std::vector<std::string>& facialFeaturesLacking() const;
  std::string facialFeatureSource(std::string_view channel) const;
  std::vector<std::string> expressionNames() const;
  std::string lookAtType() const;

  struct State;

 private:
  explicit GltfAvatar(std::unique_ptr<State> state);
  void aimEyes(const Posture& posture, std::span<plugin::JointTransform> local) const;

  std::vector<plugin::CharacterVariant> doVariants() const noexcept override;
  std::string doSelectedVariant() const noexcept override;
  Status doSelectVariant(std::string_view id) noexcept override;
  Result<plugin::BodySkeleton> doSkeleton() const noexcept override;
  std::size_t doJointCount() const noexcept override;
  Status doPose(const Posture& posture,
                std::span<plugin::JointTransform> local) const noexcept override;
  std::size_t doLevelOfDetailCount() const noexcept override;
  Result<plugin::LevelOfDetail> doLevelOfDetail(std::size_t level) const noexcept override;
  std::vector<std::string> doMorphTargetNames() const noexcept override;
  Status doMorphWeights(const Posture& posture, std::span<float> weights) const noexcept override;
  Result<std::vector<plugin::FacialChoice>> doFacialChoices() const noexcept override;

  std::unique_ptr<State> state_;
};

}  // namespace signwright::avatar
