#pragma once
// One rule for which plugin of a kind a front end uses: the one the person asked for (--avatar,
// --renderer, the editor's choice), else the kind's preferred plugin when it loaded, else the
// first loaded plugin of the kind (in the registry's order). The command line and the editor both
// choose through it, so with a second renderer installed they draw with the same one.

#include <optional>
#include <string>
#include <string_view>

#include "signwright/kernel/plugin/abi.hpp"
#include "signwright/kernel/result.hpp"
#include "signwright/plugin_host/plugin_registry.hpp"

namespace signwright::app {

inline constexpr const char* kPreferredBodyModel = "org.signwright.avatar.generated";
inline constexpr const char* kPreferredRenderer = "org.signwright.renderer.gl";

// The preferred plugin of `kind`, or "" when the kind has none.
std::string_view preferredPlugin(plugin::PluginKind kind);

// The id of the plugin to use. The error says what was loaded; `asked` names a plugin the person
// gave, so a front end can tell bad input (a wrong id) from a missing plugin.
Result<std::string> choosePlugin(const plugin::PluginRegistry& registry, plugin::PluginKind kind,
                                 const std::optional<std::string>& asked);

}  // namespace signwright::app
