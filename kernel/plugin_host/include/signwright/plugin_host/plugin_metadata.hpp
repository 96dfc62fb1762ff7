#pragma once
// The metadata file beside each plugin library ("signwright.plugin/1"): enough to list a plugin,
// resolve its dependencies and configure it without loading it. docs/plugins.md describes it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/plugin/abi.hpp"
#include "signwright/kernel/plugin/setting_rule.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::plugin {

inline constexpr std::string_view kPluginMetadataFormat = "signwright.plugin/1";

struct PluginMetadata {
  std::string id;  // reverse domain name: letters, digits, '.', '-', '_'
  PluginKind kind = PluginKind::BodyModel;
  std::string version;  // the plugin's own version, "1.2.0"
  std::string description;
  std::string license;               // SPDX expression, "MIT"
  std::vector<std::string> depends;  // ids (or provided names) of plugins it needs loaded first
  std::vector<std::string>
      provides;  // other names it answers to ("org.signwright.notation.hamnosys")
  // Configuration keys with their defaults: {"key": value}. Descriptions are kept beside, and
  // the rules of the keys that declare a "type", "min", "max" or "values".
  nlohmann::ordered_json configuration = nlohmann::ordered_json::object();
  nlohmann::ordered_json configurationDescriptions = nlohmann::ordered_json::object();
  SettingRules configurationRules;
};

// Every problem is reported, one line each, "path: why".
Result<PluginMetadata> parsePluginMetadata(std::string_view text);

// The metadata defaults with `overrides` (a JSON object) applied. Fails on an unknown key, on a
// value that breaks its key's rule, or (for a key without one) of another JSON type than its
// default.
Result<nlohmann::ordered_json> applyConfiguration(const PluginMetadata& metadata,
                                                  const nlohmann::ordered_json& overrides);

}  // namespace signwright::plugin
