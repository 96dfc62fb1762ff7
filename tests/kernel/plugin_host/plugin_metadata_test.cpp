// The metadata file beside each plugin ("signwright.plugin/1") and configuration overrides.
#include "signwright/plugin_host/plugin_metadata.hpp"

#include <gtest/gtest.h>

namespace signwright::plugin {
namespace {

using nlohmann::ordered_json;

std::string errorOf(std::string_view text) {
  auto result = parsePluginMetadata(text);
  EXPECT_FALSE(result.ok()) << text;
  return result.ok() ? std::string() : result.error().message;
}

TEST(PluginMetadata, ReadsEveryField) {
  auto metadata = parsePluginMetadata(R"({
    "format": "signwright.plugin/1", "id": "org.example.hamnosys", "kind": "notation-system",
    "version": "0.3.1", "description": "HamNoSys 4", "license": "MIT",
    "depends": ["org.example.fonts"], "provides": ["org.signwright.notation.hamnosys"],
    "configuration": {
      "font": {"default": "HamNoSysUnicode", "description": "font for symbols"},
      "strict": {"default": false}
    }})");
  ASSERT_TRUE(metadata.ok()) << metadata.error().message;
  EXPECT_EQ(metadata->id, "org.example.hamnosys");
  EXPECT_EQ(metadata->kind, PluginKind::NotationSystem);
  EXPECT_EQ(metadata->version, "0.3.1");
  EXPECT_EQ(metadata->license, "MIT");
  EXPECT_EQ(metadata->depends, std::vector<std::string>{"org.example.fonts"});
  EXPECT_EQ(metadata->provides, std::vector<std::string>{"org.signwright.notation.hamnosys"});
  EXPECT_EQ(metadata->configuration,
            (ordered_json{{"font", "HamNoSysUnicode"}, {"strict", false}}));
  EXPECT_EQ(metadata->configurationDescriptions["font"], "font for symbols");
  EXPECT_EQ(metadata->configurationDescriptions["strict"], "");
}

TEST(PluginMetadata, OptionalFieldsMayBeLeftOut) {
  auto metadata = parsePluginMetadata(
      R"({"format": "signwright.plugin/1", "id": "a.b", "kind": "importer", "version": "1"})");
  ASSERT_TRUE(metadata.ok()) << metadata.error().message;
  EXPECT_TRUE(metadata->depends.empty());
  EXPECT_TRUE(metadata->configuration.empty());
}

TEST(PluginMetadata, EveryProblemIsNamed) {
  EXPECT_EQ(
      errorOf(R"({"format": "signwright.plugin/2", "id": "a b", "kind": "avatar", "vers": 1})"),
      "vers: unknown field\nformat: expected \"signwright.plugin/1\", found "
      "\"signwright.plugin/2\"\nid: 'a b' is not a plugin id (letters, digits, '.', '-', "
      "'_')\nkind: 'avatar' is not one of body-model, renderer, notation-system, "
      "input-device, exporter, importer\nversion: missing");
  EXPECT_EQ(errorOf(R"({"id": 3, "kind": "renderer", "version": ""})"),
            "format: missing\nid: expected a string, found a number\nversion: empty");
  EXPECT_EQ(errorOf(R"({"format": "signwright.plugin/1", "id": "x", "kind": "renderer",
                        "version": "1", "depends": ["x", 4, "no way"]})"),
            "depends[1]: expected a string, found a number\ndepends[2]: 'no way' is not a plugin "
            "id\ndepends: a plugin cannot depend on itself");
  EXPECT_EQ(errorOf(R"({"format": "signwright.plugin/1", "id": "x", "kind": "renderer",
                        "version": "1", "configuration": {"a": 1, "b": {"value": 2},
                        "c": {"default": 1, "description": 5}}})"),
            "configuration.a: expected {\"default\": ..., \"description\": ...}, found a "
            "number\nconfiguration.b.value: unknown field\nconfiguration.b.default: "
            "missing\nconfiguration.c.description: expected a string, found a number");
  EXPECT_EQ(errorOf("[1, 2]"), "expected a JSON object, found an array");
  EXPECT_EQ(errorOf("{").rfind("not valid JSON: [json.exception.parse_error.101]", 0), 0u);
}

TEST(PluginConfiguration, OverridesReplaceDefaultsOfTheSameType) {
  PluginMetadata metadata;
  metadata.configuration = {{"rate", 120}, {"port", "/dev/ttyUSB0"}, {"extra", nullptr}};
  auto configuration = applyConfiguration(metadata, {{"rate", 90.5}, {"extra", {1, 2}}});
  ASSERT_TRUE(configuration.ok()) << configuration.error().message;
  EXPECT_EQ(*configuration,
            (ordered_json{{"rate", 90.5}, {"port", "/dev/ttyUSB0"}, {"extra", {1, 2}}}));
  EXPECT_EQ(applyConfiguration(metadata, {{"rate", "fast"}, {"baud", 9600}}).error().message,
            "configuration.rate: expected a number like its default, found a string\n"
            "configuration.baud: unknown key (known: 'rate', 'port', 'extra')");
  EXPECT_EQ(applyConfiguration(metadata, ordered_json::array()).error().message,
            "configuration: expected an object, found an array");
}

TEST(PluginConfiguration, DeclaredRulesCheckDefaultsAndOverrides) {
  auto metadata = parsePluginMetadata(R"({
    "format": "signwright.plugin/1", "id": "a.b", "kind": "input-device", "version": "1",
    "configuration": {
      "baud": {"default": 115200, "type": "integer", "min": 50, "max": 4000000},
      "rate": {"default": 100, "min": 1},
      "hand": {"default": "right", "values": ["right", "left"]},
      "lockStep": {"default": true, "type": "boolean"},
      "name": {"default": ""}
    }})");
  ASSERT_TRUE(metadata.ok()) << metadata.error().message;
  EXPECT_EQ(metadata->configurationRules.size(), 4u);
  EXPECT_EQ(metadata->configurationRules.at("rate").type, SettingType::Number);
  EXPECT_EQ(metadata->configurationRules.at("hand").values,
            (std::vector<std::string>{"right", "left"}));
  auto configuration = applyConfiguration(*metadata, {{"baud", 9600}, {"hand", "left"}});
  ASSERT_TRUE(configuration.ok()) << configuration.error().message;
  EXPECT_EQ((*configuration)["baud"], 9600);
  EXPECT_EQ((*configuration)["rate"], 100);
  EXPECT_EQ(applyConfiguration(
                *metadata,
                {{"baud", 9600.5}, {"rate", 0}, {"hand", "middle"}, {"lockStep", 1}, {"name", 2}})
                .error()
                .message,
            "configuration.baud: expected an integer in [50, 4e+06], found 9600.5\n"
            "configuration.rate: expected a number >= 1, found 0\n"
            "configuration.hand: expected \"right\" or \"left\", found \"middle\"\n"
            "configuration.lockStep: expected true or false, found 1\n"
            "configuration.name: expected a string like its default, found a number");
}

TEST(PluginConfiguration, WrongRulesAreNamed) {
  EXPECT_EQ(errorOf(R"({"format": "signwright.plugin/1", "id": "x", "kind": "renderer",
                        "version": "1", "configuration": {
                        "a": {"default": 1, "type": "float"},
                        "b": {"default": "x", "min": 0},
                        "c": {"default": 5, "min": 10, "max": 1},
                        "d": {"default": 1, "values": ["1"]},
                        "e": {"default": "up", "values": ["left", "right"]},
                        "f": {"default": 0, "max": "ten"}}})"),
            "configuration.a.type: expected one of any, number, integer, string, boolean, array, "
            "object, found \"float\"\n"
            "configuration.b.min: only a number or integer setting has one\n"
            "configuration.c: min is above max\n"
            "configuration.d.values: only a string setting has them\n"
            "configuration.e.default: expected \"left\" or \"right\", found \"up\"\n"
            "configuration.f.max: expected a number, found a string");
}

TEST(SettingRule, SaysWhatAValueShouldHaveBeen) {
  const SettingRule baud{SettingType::Integer, 50, 4000000, {}};
  EXPECT_FALSE(settingProblem(baud, 9600));
  EXPECT_EQ(settingProblem(baud, 10), "an integer in [50, 4e+06]");
  EXPECT_EQ(settingProblem(baud, "fast"), "an integer in [50, 4e+06]");
  const SettingRule mode{SettingType::String, {}, {}, {"auto", "libusb", "poll"}};
  EXPECT_FALSE(settingProblem(mode, "poll"));
  EXPECT_EQ(settingProblem(mode, "usb"), "\"auto\", \"libusb\" or \"poll\"");
  EXPECT_FALSE(settingProblem(SettingRule{}, nullptr));
  EXPECT_EQ(settingTypeFromName("integer"), SettingType::Integer);
  EXPECT_EQ(settingTypeName(SettingType::Boolean), "boolean");
  EXPECT_FALSE(settingTypeFromName("float"));
}

}  // namespace
}  // namespace signwright::plugin
