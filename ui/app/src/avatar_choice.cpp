#include "signwright/app/avatar_choice.hpp"

#include <algorithm>
#include <cctype>

#include "signwright/app/plugin_choice.hpp"
#include "signwright/lexicon/user_lexicon.hpp"

namespace signwright::app {

namespace fs = std::filesystem;

bool isAvatarFileName(const fs::path& name) {
  std::string extension = name.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".glb" || extension == ".gltf" || extension == ".vrm";
}

std::optional<fs::path> userAvatarFolder() {
  auto lexicon = lexicon::userLexiconPath();
  if (!lexicon.ok()) return std::nullopt;
  return lexicon->parent_path() / "avatars";
}

std::vector<fs::path> avatarFilesIn(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && isAvatarFileName(it->path())) files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

namespace {

AvatarChoice fileChoice(const fs::path& file) {
  return {kAvatarFilePlugin, file, {{"file", file.string()}}};
}

}  // namespace

Result<AvatarChoice> chooseAvatar(const plugin::PluginRegistry& registry,
                                  const std::optional<std::string>& asked) {
  if (!asked) {
    auto id = choosePlugin(registry, plugin::PluginKind::BodyModel, std::nullopt);
    if (!id.ok()) return id.error();
    return AvatarChoice{*id, {}, nlohmann::ordered_json::object()};
  }
  if (auto plugin = choosePlugin(registry, plugin::PluginKind::BodyModel, asked); plugin.ok()) {
    return AvatarChoice{*plugin, {}, nlohmann::ordered_json::object()};
  }
  const fs::path path(*asked);
  std::error_code ec;
  const bool exists = fs::is_regular_file(path, ec);
  if (exists || isAvatarFileName(path)) {
    if (!exists) return Error{*asked + ": no such avatar file"};
    return fileChoice(fs::absolute(path, ec));
  }
  if (auto folder = userAvatarFolder()) {
    for (const fs::path& file : avatarFilesIn(*folder)) {
      if (file.stem().string() == *asked) return fileChoice(file);
    }
  }
  std::string list;
  for (const std::string& id : registry.loaded(plugin::PluginKind::BodyModel)) {
    list += (list.empty() ? "" : ", ") + id;
  }
  return Error{"'" + *asked + "' is neither a loaded body model plugin (" +
               (list.empty() ? "none" : list) +
               ") nor an avatar file (.glb, .gltf, .vrm) nor an avatar of the avatar folder (see "
               "'signwright avatars')"};
}

Result<plugin::PluginPtr<plugin::BodyModel>> makeAvatar(plugin::PluginRegistry& registry,
                                                        const AvatarChoice& choice) {
  if (!choice.file.empty() && !registry.find(choice.plugin)) {
    return Error{choice.file.string() + ": the avatar file plugin (" + choice.plugin +
                 ") is not installed"};
  }
  auto made = registry.create<plugin::BodyModel>(choice.plugin, choice.overrides);
  if (made.ok()) return made;
  if (choice.file.empty()) return Error{choice.plugin + ": " + made.error().message};
  // A file's reason starts with the file: the registry's "plugin '...': " says nothing more.
  const std::string prefix = "plugin '" + choice.plugin + "': ";
  std::string why = made.error().message;
  if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
  return Error{why};
}

std::string avatarLacks(const plugin::BodyModel& model) {
  const std::string selected = model.selectedVariant();
  for (const plugin::CharacterVariant& variant : model.variants()) {
    if (variant.id != selected) continue;
    const auto at = variant.description.find("lacks: ");
    if (at != std::string::npos) return variant.description.substr(at + 7);
  }
  return "";
}

std::vector<AvatarEntry> listAvatars(plugin::PluginRegistry& registry,
                                     const std::vector<fs::path>& moreFolders) {
  std::vector<AvatarEntry> out;
  for (const std::string& id : registry.loaded(plugin::PluginKind::BodyModel)) {
    auto model = registry.instance<plugin::BodyModel>(id);
    if (!model.ok() || (*model)->variants().empty()) continue;  // the file plugin without a file
    out.push_back({id, id, {}, (*model)->variants(), {}});
  }
  std::vector<fs::path> folders = moreFolders;
  if (auto folder = userAvatarFolder()) folders.insert(folders.begin(), *folder);
  for (const fs::path& folder : folders) {
    for (const fs::path& file : avatarFilesIn(folder)) {
      AvatarEntry entry{file.stem().string(), kAvatarFilePlugin, file, {}, {}};
      auto made = makeAvatar(registry, fileChoice(file));
      if (made.ok()) {
        entry.characters = (*made)->variants();
      } else {
        entry.problem = made.error().message;
      }
      out.push_back(std::move(entry));
    }
  }
  return out;
}

}  // namespace signwright::app
