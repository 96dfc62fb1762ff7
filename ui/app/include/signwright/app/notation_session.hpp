#pragma once
// Notation systems for the front ends: the notation system plugin whose info().id is a system
// name ("stokoe", "hamnosys", "signwriting"), made with the session's lexicon when the work needs
// its hand configurations and names (transcribing and seeding), found through the plugin host and
// used only through the NotationSystem interface.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "signwright/app/session.hpp"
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

// Reads notation texts with the session's notation systems, whose plugins are loaded the first
// time a text is checked: why a text does not read ("offset N: why", the first issue the system
// reports), or nothing, also for a system no plugin provides. An import checks what it stores.
class NotationChecker {
 public:
  explicit NotationChecker(SessionOptions options) : options_(std::move(options)) {}
  std::optional<std::string> check(const std::string& system, std::string_view code);

 private:
  SessionOptions options_;
  std::unique_ptr<plugin::PluginRegistry> registry_;
  std::map<std::string, std::optional<std::string>> pluginIds_;  // system -> plugin id (or none)
};

}  // namespace signwright::app
