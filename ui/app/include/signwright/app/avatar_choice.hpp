#pragma once
// Which avatar a front end uses: --avatar names a body model plugin by id, or an avatar file
// (.glb, .gltf, .vrm) that the avatar file plugin (plugins/avatar_gltf) loads, or the id of a file
// in the user's avatar folder; without it, the plugin choice rule (plugin_choice.hpp). And the
// list of avatars `signwright avatars` prints: the body model plugins and the files.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/result.hpp"
#include "signwright/plugin_host/plugin_registry.hpp"

namespace signwright::app {

inline constexpr const char* kAvatarFilePlugin = "org.signwright.avatar.gltf";

// Whether a name ends with .glb, .gltf or .vrm (any case).
bool isAvatarFileName(const std::filesystem::path& name);

// The user's avatar folder: $XDG_DATA_HOME/signwright/avatars (else ~/.local/share/...).
std::optional<std::filesystem::path> userAvatarFolder();

// The avatar files in a folder (not below it), sorted by name; none when it does not exist.
std::vector<std::filesystem::path> avatarFilesIn(const std::filesystem::path& folder);

struct AvatarChoice {
  std::string plugin;                // the body model plugin's id
  std::filesystem::path file;        // the avatar file, or empty for a plugin's own avatar
  nlohmann::ordered_json overrides;  // the plugin's configuration overrides ({"file": ...})
};

// What `asked` (--avatar) names: a loaded body model plugin; else an existing file, or a name
// ending .glb/.gltf/.vrm (then it must exist); else the id (file name without extension) of a
// file in the avatar folder. Without `asked`, the plugin choice rule. The error says what was
// tried; a front end treats it as bad input when `asked` was given.
Result<AvatarChoice> chooseAvatar(const plugin::PluginRegistry& registry,
                                  const std::optional<std::string>& asked);

// The body model of a choice, made: a file that is broken or not a humanoid fails with the reason.
Result<plugin::PluginPtr<plugin::BodyModel>> makeAvatar(plugin::PluginRegistry& registry,
                                                        const AvatarChoice& choice);

// What an avatar lacks, as its selected character's description says after "lacks: " (the avatar
// file plugin lists the canonical parts it found no bone for there), or "".
std::string avatarLacks(const plugin::BodyModel& model);

struct AvatarEntry {
  std::string id;              // what --avatar takes: a plugin id, or the file's id
  std::string plugin;          // the body model plugin that gives it
  std::filesystem::path file;  // the file, or empty
  std::vector<plugin::CharacterVariant> characters;  // empty when it could not be loaded
  std::string problem;                               // why it could not be loaded, or empty
};

// Every loaded body model plugin that offers characters, then every file of the avatar folder
// (and of `moreFolders`), each loaded to say what it is or why it cannot be used.
std::vector<AvatarEntry> listAvatars(plugin::PluginRegistry& registry,
                                     const std::vector<std::filesystem::path>& moreFolders = {});

}  // namespace signwright::app
