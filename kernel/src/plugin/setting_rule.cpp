#include "signwright/kernel/plugin/setting_rule.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

namespace signwright::plugin {
namespace {

constexpr std::array<std::pair<SettingType, std::string_view>, 7> kTypeNames{{
    {SettingType::Any, "any"},
    {SettingType::Number, "number"},
    {SettingType::Integer, "integer"},
    {SettingType::String, "string"},
    {SettingType::Boolean, "boolean"},
    {SettingType::Array, "array"},
    {SettingType::Object, "object"},
}};

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// "a number in [1, 10]", "an integer >= 0", "a number".
std::string numberWanted(const SettingRule& rule) {
  std::string wanted = rule.type == SettingType::Integer ? "an integer" : "a number";
  if (rule.min && rule.max) {
    wanted += " in [" + formatNumber(*rule.min) + ", " + formatNumber(*rule.max) + "]";
  } else if (rule.min) {
    wanted += " >= " + formatNumber(*rule.min);
  } else if (rule.max) {
    wanted += " <= " + formatNumber(*rule.max);
  }
  return wanted;
}

// "\"right\" or \"left\"", "\"auto\", \"libusb\" or \"poll\"".
std::string choiceList(const std::vector<std::string>& values) {
  std::string list;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) list += i + 1 == values.size() ? " or " : ", ";
    list += "\"" + values[i] + "\"";
  }
  return list;
}

bool numberFits(const SettingRule& rule, const nlohmann::ordered_json& value) {
  if (!value.is_number()) return false;
  const double number = value.get<double>();
  if (!std::isfinite(number)) return false;
  if (rule.type == SettingType::Integer && std::floor(number) != number) return false;
  return (!rule.min || number >= *rule.min) && (!rule.max || number <= *rule.max);
}

}  // namespace

std::string_view settingTypeName(SettingType type) {
  for (const auto& [known, name] : kTypeNames) {
    if (known == type) return name;
  }
  return "any";
}

std::optional<SettingType> settingTypeFromName(std::string_view name) {
  for (const auto& [type, known] : kTypeNames) {
    if (known == name) return type;
  }
  return std::nullopt;
}

std::optional<std::string> settingProblem(const SettingRule& rule,
                                          const nlohmann::ordered_json& value) {
  switch (rule.type) {
    case SettingType::Any:
      return std::nullopt;
    case SettingType::Number:
    case SettingType::Integer:
      if (numberFits(rule, value)) return std::nullopt;
      return numberWanted(rule);
    case SettingType::String:
      if (!value.is_string()) {
        return rule.values.empty() ? std::string("a string") : choiceList(rule.values);
      }
      if (rule.values.empty() || std::find(rule.values.begin(), rule.values.end(),
                                           value.get<std::string>()) != rule.values.end()) {
        return std::nullopt;
      }
      return choiceList(rule.values);
    case SettingType::Boolean:
      if (value.is_boolean()) return std::nullopt;
      return std::string("true or false");
    case SettingType::Array:
      if (value.is_array()) return std::nullopt;
      return std::string("an array");
    case SettingType::Object:
      if (value.is_object()) return std::nullopt;
      return std::string("an object");
  }
  return std::nullopt;
}

}  // namespace signwright::plugin
