#include "signwright/app/notation_session.hpp"

#include <nlohmann/json.hpp>

namespace signwright::app {

using plugin::NotationSystem;

std::optional<std::string> findNotationSystem(plugin::PluginRegistry& registry,
                                              const std::string& system) {
  for (const std::string& id : registry.loaded(plugin::PluginKind::NotationSystem)) {
    auto shared = registry.instance<NotationSystem>(id);
    if (shared && (*shared)->info().id == system) return id;
  }
  return std::nullopt;
}

std::string knownNotationSystems(plugin::PluginRegistry& registry) {
  std::string names;
  for (const std::string& id : registry.loaded(plugin::PluginKind::NotationSystem)) {
    auto made = registry.instance<NotationSystem>(id);
    if (!made) continue;
    names += (names.empty() ? "" : ", ") + (*made)->info().id;
  }
  return names.empty() ? "none (no notation system plugin was found)" : names;
}

Result<plugin::PluginPtr<NotationSystem>> makeNotationSystem(
    plugin::PluginRegistry& registry, const std::string& pluginId,
    const std::optional<std::filesystem::path>& lexicon) {
  nlohmann::ordered_json options = nlohmann::ordered_json::object();
  const auto info = registry.find(pluginId);
  if (lexicon && info && info->metadata && info->metadata->configuration.contains("lexicon"))
    options["lexicon"] = lexicon->string();
  auto made = registry.create<NotationSystem>(pluginId, options);
  if (!made) return Error{"plugin " + pluginId + ": " + made.error().message};
  return made;
}

std::optional<std::string> NotationChecker::check(const std::string& system,
                                                  std::string_view code) {
  if (!registry_) registry_ = loadPlugins(options_);
  auto known = pluginIds_.find(system);
  if (known == pluginIds_.end())
    known = pluginIds_.emplace(system, findNotationSystem(*registry_, system)).first;
  if (!known->second) return std::nullopt;
  auto shared = registry_->instance<NotationSystem>(*known->second);
  if (!shared) return std::nullopt;
  const auto issues = (*shared)->validate(code);
  if (issues.empty()) return std::nullopt;
  return "offset " + std::to_string(issues.front().offset) + ": " + issues.front().reason;
}

}  // namespace signwright::app
