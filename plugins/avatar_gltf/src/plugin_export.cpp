// The avatar file body model as a plugin: its configuration's "file" names the .glb, .gltf or .vrm.
//
// The plugin host makes each plugin's first object with the metadata's defaults, where no file is
// named. That object is an avatar without a file: it offers no character, and every call that
// needs a body says to give a file; objects made with a file (--avatar FILE) are real avatars.
#include "signwright/avatar_gltf/gltf_avatar.hpp"
#include "signwright/kernel/plugin/export.hpp"

namespace {

using namespace signwright;

const Error& noFile() {
  static const Error error{
      "no avatar file given: name a .glb, .gltf or .vrm file (--avatar FILE, the configuration's "
      "'file')"};
  return error;
}

class AvatarWithoutFile final : public plugin::BodyModel {
  std::vector<plugin::CharacterVariant> doVariants() const noexcept override { return {}; }
  std::string doSelectedVariant() const noexcept override { return ""; }
  Status doSelectVariant(std::string_view) noexcept override { return noFile(); }
  Result<plugin::BodySkeleton> doSkeleton() const noexcept override { return noFile(); }
  std::size_t doJointCount() const noexcept override { return 0; }
  Status doPose(const Posture&, std::span<plugin::JointTransform>) const noexcept override {
    return noFile();
  }
  std::size_t doLevelOfDetailCount() const noexcept override { return 0; }
  Result<plugin::LevelOfDetail> doLevelOfDetail(std::size_t) const noexcept override {
    return noFile();
  }
  std::vector<std::string> doMorphTargetNames() const noexcept override { return {}; }
  Status doMorphWeights(const Posture&, std::span<float>) const noexcept override {
    return noFile();
  }
  Result<std::vector<plugin::FacialChoice>> doFacialChoices() const noexcept override {
    return noFile();
  }
};

Result<std::unique_ptr<plugin::BodyModel>> createAvatar(const plugin::PluginContext& context) {
  avatar::GltfAvatarOptions options;
  if (context.configuration.contains("file") && context.configuration["file"].is_string()) {
    options.file = context.configuration["file"].get<std::string>();
  }
  if (context.configuration.contains("cacheDirectory") &&
      context.configuration["cacheDirectory"].is_string()) {
    options.cacheDirectory = context.configuration["cacheDirectory"].get<std::string>();
  }
  if (options.file.empty()) return std::unique_ptr<plugin::BodyModel>(new AvatarWithoutFile());
  auto made = avatar::GltfAvatar::create(options);
  if (!made.ok()) return made.error();
  return std::unique_ptr<plugin::BodyModel>(std::move(made).value());
}

}  // namespace

SIGNWRIGHT_PLUGIN_BODY_MODEL(createAvatar)
