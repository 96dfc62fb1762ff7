#pragma once
// The generated avatar: a body model (signwright::plugin::BodyModel) whose human is built by code
// from the canonical body, with no asset files: a clothed body, a head with hair, eyes that turn,
// eyelids, eyebrows and a face that deforms with morph targets, and hands of 16 parts with nails.
// docs/rendering.md describes it; plugins/avatar_generated/README.md how it is made.
//
// Meshes are generated on first use per character (both levels of detail together, a few seconds)
// and kept; they are also written to a disk cache that later processes read in milliseconds
// (signwright/kernel/plugin/mesh_cache.hpp). All methods may be called from several threads.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::avatar {

// Levels of detail of the generated avatar.
// A renderer given plugin::kAutomaticLevelOfDetail takes the coarsest that looks the same at the
// size the body is drawn (signwright::plugin::chooseLevelOfDetail).
inline constexpr std::size_t kFineLevel = 0;       // close-ups, large views (~100,000 triangles)
inline constexpr std::size_t kLightLevel = 1;      // a whole body up to ~1000 px tall (~20,000)
inline constexpr std::size_t kThumbnailLevel = 2;  // a whole body in a small thumbnail (~5,000)

struct GeneratedAvatarOptions {
  std::string character = "adult-female-medium";  // a character id of the pool
  // A signwright.avatar-characters/1 document replacing the built-in pool; empty for the built-in.
  std::string characterPool;
  // A signwright.avatar-face/1 document replacing the built-in face rig; empty for the built-in.
  std::string faceRig;
  // Where generated meshes are cached: empty for $XDG_CACHE_HOME/signwright/avatar-generated
  // (else ~/.cache/...), "none" for no cache, or a folder.
  std::string cacheDirectory;
};

class GeneratedAvatar final : public plugin::BodyModel {
 public:
  static Result<std::unique_ptr<GeneratedAvatar>> create(const GeneratedAvatarOptions& options);
  ~GeneratedAvatar() override;

  struct State;

 private:
  explicit GeneratedAvatar(std::unique_ptr<State> state);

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
