#include "test_avatars.hpp"

#include <stdlib.h>

namespace signwright::test {

namespace fs = std::filesystem;

ExportPlugins& exportPlugins(const std::string& pluginDirectory) {
  static ExportPlugins loaded = [&] {
    ExportPlugins p;
    p.registry = std::make_unique<plugin::PluginRegistry>(std::vector<plugin::SearchDirectory>{
        {pluginDirectory, plugin::SearchOrigin::Option, true}});
    p.registry->discover();
    p.registry->loadAll();
    auto exporter = p.registry->instance<plugin::Exporter>("org.signwright.export.gltf");
    auto avatar = p.registry->instance<plugin::BodyModel>("org.signwright.avatar.generated");
    if (exporter.ok()) p.exporter = *exporter;
    if (avatar.ok()) p.avatar = *avatar;
    return p;
  }();
  return loaded;
}

fs::path makeTempDir(const std::string& prefix) {
  std::string pattern = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (!mkdtemp(pattern.data())) return {};
  return pattern;
}

Status exportAvatar(ExportPlugins& plugins, const std::string& kind, const fs::path& file,
                    const nlohmann::ordered_json& options, const std::vector<Posture>& postures) {
  if (!plugins.exporter || !plugins.avatar)
    return Error{"the glTF exporter or the avatar is missing"};
  auto found = plugin::findExportKind(plugins.exporter->kinds(), kind);
  if (!found.ok()) return found.error();
  plugin::ExportClip clip;
  clip.fps = 30.0;
  clip.postures = postures;
  clip.cameras.resize(postures.size());
  clip.bodyModel = plugins.avatar.get();
  auto completed = plugin::completeExportOptions(*found, options);
  if (!completed.ok()) return completed.error();
  clip.options = *completed;
  return plugins.exporter->writeMotion(clip, kind, file, plugin::silentExportMonitor());
}

TestAvatars::~TestAvatars() {
  std::error_code ignored;
  if (!dir.empty()) fs::remove_all(dir, ignored);
}

const TestAvatars& testAvatars(const std::string& pluginDirectory) {
  static const TestAvatars made = [&] {
    TestAvatars out;
    out.dir = makeTempDir("signwright-avatars");
    if (out.dir.empty()) return out;
    out.own = out.dir / "own.glb";
    out.ownGltf = out.dir / "own.gltf";
    out.mixamo = out.dir / "mixamo.glb";
    out.vrm = out.dir / "signer.vrm";
    using json = nlohmann::ordered_json;
    const std::vector<std::tuple<const char*, fs::path, json>> wanted = {
        {"glb", out.own, json::object()},
        {"gltf", out.ownGltf, json::object()},
        {"glb", out.mixamo, {{"boneNames", "mixamo"}, {"restPose", "a-pose"}, {"armLength", 0.85}}},
        {"vrm", out.vrm, {{"armLength", 1.1}}}};
    for (const auto& [kind, file, options] : wanted) {
      if (!exportAvatar(exportPlugins(pluginDirectory), kind, file, options).ok()) {
        fs::remove(file);
      }
    }
    return out;
  }();
  return made;
}

}  // namespace signwright::test
