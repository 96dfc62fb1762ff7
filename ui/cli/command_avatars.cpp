// signwright avatars [--json] [--dir DIR]...
#include <iostream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "lexicon_access.hpp"
#include "signwright/app/avatar_choice.hpp"
#include "signwright/app/session.hpp"

namespace signwright::cli {
namespace {

using nlohmann::ordered_json;

int runAvatars(CommandContext& ctx) {
  Arguments args(ctx.args, {"--json"}, {"--dir"});
  if (!args.ok()) return ctx.fail(kExitBadInput, args.error());
  if (!args.positionals().empty()) return ctx.fail(kExitBadInput, "takes no arguments");
  std::vector<std::filesystem::path> folders;
  for (const std::string& dir : args.all("--dir")) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
      return ctx.fail(kExitBadInput, "--dir: " + dir + ": no such folder");
    }
    folders.emplace_back(dir);
  }
  auto registry = app::loadPlugins(sessionOptions(ctx));
  const std::vector<app::AvatarEntry> avatars = app::listAvatars(*registry, folders);
  const auto folder = app::userAvatarFolder();

  if (args.flag("--json")) {
    ordered_json list = ordered_json::array();
    for (const app::AvatarEntry& avatar : avatars) {
      ordered_json entry = {{"id", avatar.id}, {"plugin", avatar.plugin}};
      entry["file"] = avatar.file.empty() ? ordered_json() : ordered_json(avatar.file.string());
      ordered_json characters = ordered_json::array();
      for (const plugin::CharacterVariant& c : avatar.characters) {
        characters.push_back({{"id", c.id}, {"name", c.name}, {"description", c.description}});
      }
      entry["characters"] = std::move(characters);
      if (!avatar.problem.empty()) entry["problem"] = avatar.problem;
      list.push_back(std::move(entry));
    }
    ctx.out << ordered_json{{"format", "signwright.avatars/1"},
                            {"folder", folder ? ordered_json(folder->string()) : ordered_json()},
                            {"avatars", std::move(list)}}
                   .dump(2)
            << '\n';
    return kExitOk;
  }
  for (const app::AvatarEntry& avatar : avatars) {
    ctx.out << avatar.id << "  ("
            << (avatar.file.empty() ? "plugin" : "file " + avatar.file.string()) << ")\n";
    if (!avatar.problem.empty()) ctx.out << "  cannot be used: " << avatar.problem << '\n';
    for (const plugin::CharacterVariant& c : avatar.characters) {
      ctx.out << "  " << c.id << "  " << c.name << ": " << c.description << '\n';
    }
  }
  if (folder) ctx.out << "Avatar folder: " << folder->string() << '\n';
  return kExitOk;
}

const CommandRegistration avatars{
    {"avatars", "list the avatars: body model plugins and avatar files (.vrm, .glb, .gltf)",
     "usage: signwright avatars [--json] [--dir DIR]...\n\n"
     "Lists what --avatar takes (render, export, posture fk): every body model plugin with its\n"
     "characters, then every .vrm, .glb and .gltf file of the avatar folder\n"
     "($XDG_DATA_HOME/signwright/avatars, else ~/.local/share/signwright/avatars) and of each\n"
     "--dir, by its id (the file name without its extension). Each file is loaded: a glTF or VRM\n"
     "humanoid says what it is and what it lacks (no fingers, no neck, ...); a file that is\n"
     "broken or not a humanoid says why it cannot be used. --avatar also takes a file's path.\n"
     "With --json prints a signwright.avatars/1 document. See docs/avatars.md.\n",
     runAvatars}};

}  // namespace
}  // namespace signwright::cli
