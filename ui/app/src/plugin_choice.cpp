#include "signwright/app/plugin_choice.hpp"

#include <algorithm>

namespace signwright::app {

std::string_view preferredPlugin(plugin::PluginKind kind) {
  switch (kind) {
    case plugin::PluginKind::BodyModel:
      return kPreferredBodyModel;
    case plugin::PluginKind::Renderer:
      return kPreferredRenderer;
    default:
      return {};
  }
}

Result<std::string> choosePlugin(const plugin::PluginRegistry& registry, plugin::PluginKind kind,
                                 const std::optional<std::string>& asked) {
  const auto loaded = registry.loaded(kind);
  if (asked) {
    if (auto info = registry.find(*asked); info && info->state == plugin::PluginState::Loaded &&
                                           info->metadata && info->metadata->kind == kind) {
      return info->metadata->id;
    }
    std::string list;
    for (const std::string& id : loaded) list += (list.empty() ? "" : ", ") + id;
    return Error{"no loaded " + std::string(plugin::kindName(kind)) + " plugin '" + *asked +
                 "' (loaded: " + (list.empty() ? "none" : list) + "; see 'signwright plugins')"};
  }
  const std::string_view preferred = preferredPlugin(kind);
  if (!preferred.empty() && std::find(loaded.begin(), loaded.end(), preferred) != loaded.end())
    return std::string(preferred);
  if (!loaded.empty()) return loaded.front();
  return Error{"no " + std::string(plugin::kindName(kind)) +
               " plugin is loaded (see 'signwright plugins')"};
}

}  // namespace signwright::app
