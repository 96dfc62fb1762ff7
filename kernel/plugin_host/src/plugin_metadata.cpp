#include "signwright/plugin_host/plugin_metadata.hpp"

#include <algorithm>
#include <string>
#include <tuple>

#include "signwright/kernel/json_reader.hpp"

namespace signwright::plugin {
namespace {

using nlohmann::ordered_json;

using Problems = JsonProblems;

std::string typeName(const ordered_json& value) {
  return std::string(jsonTypeName(value));
}

bool isIdCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '-' || c == '_';
}

bool isValidId(const std::string& id) {
  return !id.empty() && std::all_of(id.begin(), id.end(), isIdCharacter) && id.front() != '.' &&
         id.back() != '.';
}

std::string kindList() {
  std::string list;
  for (PluginKind kind : kPluginKinds)
    list += (list.empty() ? "" : ", ") + std::string(kindName(kind));
  return list;
}

// A string field; `required` ones must be present and not empty.
void readString(const ordered_json& document, const char* key, bool required, std::string& out,
                Problems& problems) {
  const auto found = document.find(key);
  if (found == document.end()) {
    if (required) problems.add(key, "missing");
    return;
  }
  if (!found->is_string()) {
    problems.expected(key, "a string", *found);
    return;
  }
  out = found->get<std::string>();
  if (required && out.empty()) problems.add(key, "empty");
}

void readIdList(const ordered_json& document, const char* key, std::vector<std::string>& out,
                Problems& problems) {
  const auto found = document.find(key);
  if (found == document.end()) return;
  if (!found->is_array()) {
    problems.expected(key, "an array of plugin ids", *found);
    return;
  }
  for (std::size_t i = 0; i < found->size(); ++i) {
    const ordered_json& item = (*found)[i];
    const std::string where = jsonItemPath(key, i);
    if (!item.is_string()) {
      problems.expected(where, "a string", item);
    } else if (!isValidId(item.get<std::string>())) {
      problems.add(where, "'" + item.get<std::string>() + "' is not a plugin id");
    } else {
      out.push_back(item.get<std::string>());
    }
  }
}

// The type a default of this JSON type has when the entry names none.
SettingType settingTypeOf(const ordered_json& value) {
  if (value.is_number()) return SettingType::Number;
  if (value.is_string()) return SettingType::String;
  if (value.is_boolean()) return SettingType::Boolean;
  if (value.is_array()) return SettingType::Array;
  if (value.is_object()) return SettingType::Object;
  return SettingType::Any;
}

// The rule a configuration entry declares ("type", "min", "max", "values"); nullopt when it
// declares none (its overrides then keep its default's JSON type) or when the declaration is wrong.
std::optional<SettingRule> readSettingRule(const std::string& where, const ordered_json& entry,
                                           const ordered_json& fallbackType, Problems& problems) {
  const auto type = entry.find("type");
  const auto min = entry.find("min");
  const auto max = entry.find("max");
  const auto values = entry.find("values");
  if (type == entry.end() && min == entry.end() && max == entry.end() && values == entry.end()) {
    return std::nullopt;
  }
  SettingRule rule;
  const std::size_t before = problems.count();
  if (type != entry.end()) {
    const auto known = type->is_string() ? settingTypeFromName(type->get<std::string>())
                                         : std::optional<SettingType>();
    if (!known) {
      problems.add(
          where + ".type",
          Problems::expectedMessage("one of any, number, integer, string, boolean, array, object",
                                    type->dump()));
    } else {
      rule.type = *known;
    }
  } else {
    rule.type = settingTypeOf(fallbackType);
  }
  const bool numeric = rule.type == SettingType::Number || rule.type == SettingType::Integer;
  for (const auto& [bound, field, name] :
       {std::tuple{&rule.min, min, "min"}, std::tuple{&rule.max, max, "max"}}) {
    if (field == entry.end()) continue;
    if (!numeric) {
      problems.add(where + "." + name, "only a number or integer setting has one");
    } else if (!field->is_number()) {
      problems.expected(where + "." + name, "a number", *field);
    } else {
      *bound = field->get<double>();
    }
  }
  if (rule.min && rule.max && *rule.min > *rule.max) problems.add(where, "min is above max");
  if (values != entry.end()) {
    if (rule.type != SettingType::String) {
      problems.add(where + ".values", "only a string setting has them");
    } else if (!values->is_array() || values->empty() ||
               !std::all_of(values->begin(), values->end(),
                            [](const ordered_json& value) { return value.is_string(); })) {
      problems.add(where + ".values", "expected an array of strings");
    } else {
      for (const ordered_json& value : *values) rule.values.push_back(value.get<std::string>());
    }
  }
  if (problems.count() != before) return std::nullopt;
  if (auto problem = settingProblem(rule, fallbackType)) {
    problems.add(where + ".default", Problems::expectedMessage(*problem, fallbackType.dump()));
    return std::nullopt;
  }
  return rule;
}

}  // namespace

Result<PluginMetadata> parsePluginMetadata(std::string_view text) {
  if (auto problem = jsonLimitProblem(text)) return Error{*problem};
  ordered_json document;
  try {
    document = ordered_json::parse(text);
  } catch (const ordered_json::exception& error) {
    return Error{"not valid JSON: " + jsonParseMessage(error.what())};
  }
  if (!document.is_object()) return Error{"expected a JSON object, found " + typeName(document)};

  Problems problems;
  PluginMetadata metadata;
  static constexpr const char* kFields[] = {"format",  "id",          "kind",
                                            "version", "description", "license",
                                            "depends", "provides",    "configuration"};
  for (const auto& [key, value] : document.items()) {
    if (std::find(std::begin(kFields), std::end(kFields), key) == std::end(kFields)) {
      problems.add(key, "unknown field");
    }
  }
  std::string format;
  readString(document, "format", true, format, problems);
  if (!format.empty() && format != kPluginMetadataFormat) {
    problems.add("format", "expected \"" + std::string(kPluginMetadataFormat) + "\", found \"" +
                               format + "\"");
  }
  readString(document, "id", true, metadata.id, problems);
  if (!metadata.id.empty() && !isValidId(metadata.id)) {
    problems.add("id", "'" + metadata.id + "' is not a plugin id (letters, digits, '.', '-', '_')");
  }
  std::string kind;
  readString(document, "kind", true, kind, problems);
  if (!kind.empty()) {
    if (auto known = kindFromName(kind)) {
      metadata.kind = *known;
    } else {
      problems.add("kind", "'" + kind + "' is not one of " + kindList());
    }
  }
  readString(document, "version", true, metadata.version, problems);
  readString(document, "description", false, metadata.description, problems);
  readString(document, "license", false, metadata.license, problems);
  readIdList(document, "depends", metadata.depends, problems);
  readIdList(document, "provides", metadata.provides, problems);
  if (std::find(metadata.depends.begin(), metadata.depends.end(), metadata.id) !=
      metadata.depends.end()) {
    problems.add("depends", "a plugin cannot depend on itself");
  }

  if (auto found = document.find("configuration"); found != document.end()) {
    if (!found->is_object()) {
      problems.expected("configuration", "an object", *found);
    } else {
      for (const auto& [key, entry] : found->items()) {
        const std::string where = "configuration." + key;
        if (!entry.is_object()) {
          problems.expected(where, "{\"default\": ..., \"description\": ...}", entry);
          continue;
        }
        for (const auto& [field, value] : entry.items()) {
          if (field != "default" && field != "description" && field != "type" && field != "min" &&
              field != "max" && field != "values") {
            problems.add(where + "." + field, "unknown field");
          }
        }
        const auto value = entry.find("default");
        if (value == entry.end()) {
          problems.add(where + ".default", "missing");
          continue;
        }
        metadata.configuration[key] = *value;
        if (auto rule = readSettingRule(where, entry, *value, problems)) {
          metadata.configurationRules[key] = std::move(*rule);
        }
        const auto description = entry.find("description");
        if (description != entry.end() && !description->is_string()) {
          problems.expected(where + ".description", "a string", *description);
        } else {
          metadata.configurationDescriptions[key] =
              description == entry.end() ? std::string() : description->get<std::string>();
        }
      }
    }
  }
  if (!problems.empty()) return Error{problems.text()};
  return metadata;
}

Result<ordered_json> applyConfiguration(const PluginMetadata& metadata,
                                        const ordered_json& overrides) {
  if (!overrides.is_object()) {
    return Error{"configuration: expected an object, found " + typeName(overrides)};
  }
  ordered_json configuration = metadata.configuration;
  Problems problems;
  for (const auto& [key, value] : overrides.items()) {
    const auto current = configuration.find(key);
    if (current == configuration.end()) {
      std::string known;
      for (const auto& [name, unused] : metadata.configuration.items()) {
        known += (known.empty() ? "'" : ", '") + name + "'";
      }
      problems.add("configuration." + key,
                   "unknown key (known: " + (known.empty() ? std::string("none") : known) + ")");
      continue;
    }
    if (const auto rule = metadata.configurationRules.find(key);
        rule != metadata.configurationRules.end()) {
      if (auto problem = settingProblem(rule->second, value)) {
        problems.add("configuration." + key, Problems::expectedMessage(*problem, value.dump()));
        continue;
      }
    } else if (!current->is_null() && typeName(*current) != typeName(value)) {
      problems.add(
          "configuration." + key,
          Problems::expectedMessage(typeName(*current) + " like its default", jsonTypeName(value)));
      continue;
    }
    *current = value;
  }
  if (!problems.empty()) return Error{problems.text()};
  return configuration;
}

}  // namespace signwright::plugin
