#pragma once
// What a plugin configuration key takes, as the plugin's metadata declares it ("type", "min",
// "max", "values" beside its "default"; docs/plugins.md). The host checks the default and a
// caller's overrides against it; a plugin checks values it is given later (a device's open
// options over its configuration) by the same rule, so neither repeats the metadata's ranges.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace signwright::plugin {

enum class SettingType : std::uint8_t { Any, Number, Integer, String, Boolean, Array, Object };

struct SettingRule {
  SettingType type = SettingType::Any;
  std::optional<double> min;        // Number and Integer only
  std::optional<double> max;        // Number and Integer only
  std::vector<std::string> values;  // the strings a String may be; empty: any string
};

// The declared rules of a plugin's configuration keys, by key. A key without one takes any value
// of its default's JSON type.
using SettingRules = std::map<std::string, SettingRule, std::less<>>;

// "any", "number", "integer", "string", "boolean", "array", "object".
std::string_view settingTypeName(SettingType type);
std::optional<SettingType> settingTypeFromName(std::string_view name);

// What `value` should have been when it breaks `rule` ("a number in [50, 4e+06]", "true or
// false", "\"stream\" or \"poll\""); nullopt when it keeps it. Callers prefix the key.
std::optional<std::string> settingProblem(const SettingRule& rule,
                                          const nlohmann::ordered_json& value);

}  // namespace signwright::plugin
