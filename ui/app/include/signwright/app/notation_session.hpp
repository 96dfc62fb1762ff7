#pragma once
// Notation systems for the front ends: the notation system plugin whose info().id is a system
// name ("stokoe", "hamnosys", "signwriting"), made with the session's lexicon when the work needs
// its hand configurations and names (transcribing and seeding), found through the plugin host and
// used only through the NotationSystem interface.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "signwright/kernel/plugin/notation_system.hpp"
#include "signwright/kernel/result.hpp"
#include "signwright/plugin_host/plugin_registry.hpp"

namespace signwright::app {

struct NotationSession {
  std::unique_ptr<plugin::PluginRegistry> registry;  // owns the plugin the system comes from
  plugin::PluginPtr<plugin::NotationSystem> system;
};

// The plugin id of the loaded notation system named `system`, nullopt when none has that name.
std::optional<std::string> findNotationSystem(plugin::PluginRegistry& registry,
                                              const std::string& system);

// The names of the loaded notation systems, for people: "stokoe, hamnosys, signwriting".
std::string knownNotationSystems(plugin::PluginRegistry& registry);

// A new notation system object of plugin `pluginId`; with `lexicon`, the plugin reads its hand
// configurations and names from that lexicon file (when its configuration has a "lexicon" key).
Result<plugin::PluginPtr<plugin::NotationSystem>> makeNotationSystem(
    plugin::PluginRegistry& registry, const std::string& pluginId,
    const std::optional<std::filesystem::path>& lexicon);

}  // namespace signwright::app
