// `signwright plugins` as a real process, over the zoo folder given by --plugins or by
// $SIGNWRIGHT_PLUGIN_PATH, over the build tree alone, and from an installed layout.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace signwright::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kZoo = SIGNWRIGHT_PLUGIN_ZOO_DIR;

// Sets (or unsets) $SIGNWRIGHT_PLUGIN_PATH for the processes started in its lifetime.
class PluginPathVariable {
 public:
  explicit PluginPathVariable(const char* value) {
    if (const char* old = std::getenv("SIGNWRIGHT_PLUGIN_PATH")) old_ = old;
    if (value != nullptr) {
      ::setenv("SIGNWRIGHT_PLUGIN_PATH", value, 1);
    } else {
      ::unsetenv("SIGNWRIGHT_PLUGIN_PATH");
    }
  }
  ~PluginPathVariable() {
    if (old_) {
      ::setenv("SIGNWRIGHT_PLUGIN_PATH", old_->c_str(), 1);
    } else {
      ::unsetenv("SIGNWRIGHT_PLUGIN_PATH");
    }
  }

 private:
  std::optional<std::string> old_;
};

const json* pluginNamed(const json& document, const std::string& name) {
  for (const json& plugin : document["plugins"]) {
    if (plugin["name"] == name) return &plugin;
  }
  return nullptr;
}

void expectZooStates(const json& document, const std::string& origin) {
  ASSERT_EQ(document["format"], "signwright.plugins/1");
  const json* notation = pluginNamed(document, "sw_zoo_flex_notation");
  ASSERT_NE(notation, nullptr) << document.dump(2);
  EXPECT_EQ((*notation)["id"], "org.signwright.zoo.flex");
  EXPECT_EQ((*notation)["kind"], "notation-system");
  EXPECT_EQ((*notation)["version"], "1.0.0");
  EXPECT_EQ((*notation)["state"], "loaded");
  EXPECT_EQ((*notation)["path"], (kZoo / "sw_zoo_flex_notation.so").string());
  EXPECT_EQ((*notation)["origin"], origin);
  EXPECT_EQ((*notation)["interface"], "org.signwright.NotationSystem/1");
  EXPECT_FALSE(notation->contains("reason"));

  const json* old = pluginNamed(document, "sw_zoo_wrong_interface_version");
  ASSERT_NE(old, nullptr);
  EXPECT_EQ((*old)["state"], "wrong-interface-version");
  EXPECT_EQ(
      (*old)["reason"],
      "implements org.signwright.Renderer/0; this Signwright expects org.signwright.Renderer/3");
  const json* twin = pluginNamed(document, "sw_zoo_twin_b");
  ASSERT_NE(twin, nullptr);
  EXPECT_EQ((*twin)["state"], "duplicate-id");
  const json* orphan = pluginNamed(document, "sw_zoo_orphan");
  ASSERT_NE(orphan, nullptr);
  EXPECT_EQ((*orphan)["state"], "bad-metadata");
  EXPECT_TRUE((*orphan)["id"].is_null());
  std::size_t zooEntries = 0;
  for (const json& plugin : document["plugins"]) {
    if (plugin["name"].get<std::string>().rfind("sw_zoo_", 0) == 0) ++zooEntries;
  }
  EXPECT_EQ(zooEntries, 24u);
}

// A real plugin cut short, as a copy that stopped or a full disk leaves it, under an id of its
// own (so that the build's whole copy does not take its place): refused with the reason before
// it is loaded, never SIGBUS, in `plugins` and in a command that uses plugins.
TEST(PluginsCommand, ATruncatedPluginIsRefusedAndTheProgramGoesOn) {
  const fs::path real = fs::path(SIGNWRIGHT_BINARY_DIR) / "bin" / "plugins" / "sw_device_5dt.so";
  ASSERT_TRUE(fs::exists(real)) << real;
  std::ifstream whole(real, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(whole)),
                          std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), std::size_t{1} << 20);
  json metadata = json::parse(std::ifstream(real.parent_path() / "sw_device_5dt.json"));
  metadata["id"] = "org.signwright.test.truncated";
  std::string pattern = (fs::temp_directory_path() / "signwright-cut-plugin-XXXXXX").string();
  ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
  const fs::path dir = pattern;
  std::ofstream(dir / "sw_cut.json") << metadata.dump(2);
  PluginPathVariable set(dir.c_str());
  for (std::size_t length : {std::size_t{1} << 10, std::size_t{16} << 10, std::size_t{128} << 10,
                             std::size_t{512} << 10, std::size_t{1} << 20}) {
    std::ofstream(dir / "sw_cut.so", std::ios::binary | std::ios::trunc)
        .write(bytes.data(), static_cast<std::streamsize>(length));
    const auto listed = runSignwright({"plugins", "--json"});
    ASSERT_EQ(listed.exitCode, 0) << length << ": " << listed.err;
    const json document = json::parse(listed.out);
    const json* cut = pluginNamed(document, "sw_cut");
    ASSERT_NE(cut, nullptr) << document.dump(2);
    EXPECT_EQ((*cut)["state"], "not-a-plugin");
    EXPECT_EQ((*cut)["reason"].get<std::string>().rfind("cannot be loaded: truncated: ", 0), 0u)
        << (*cut)["reason"];
    EXPECT_NE((*cut)["reason"].get<std::string>().find(std::to_string(length) + " bytes"),
              std::string::npos)
        << (*cut)["reason"];
    const auto devices = runSignwright({"devices", "--json"});
    EXPECT_EQ(devices.exitCode, 0) << length << ": " << devices.err;
    EXPECT_NE(devices.out.find("sim:5dt"), std::string::npos) << "the whole plugin still works";
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
}

TEST(PluginsCommand, ListsTheZooGivenWithThePluginsOption) {
  PluginPathVariable unset(nullptr);
  const auto result = runSignwright({"--plugins", kZoo.string(), "plugins", "--json"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.err, "");
  const json document = json::parse(result.out);
  expectZooStates(document, "option");
  const json& last = document["searchPath"].back();
  EXPECT_EQ(last["path"], kZoo.string());
  EXPECT_EQ(last["origin"], "option");
  EXPECT_EQ(last["exists"], true);
}

TEST(PluginsCommand, ListsTheZooGivenWithTheEnvironment) {
  const std::string value = "/nonexistent/signwright/plugins:" + kZoo.string();
  PluginPathVariable set(value.c_str());
  const auto result = runSignwright({"plugins", "--json"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const json document = json::parse(result.out);
  expectZooStates(document, "environment");
  bool missingListed = false;
  for (const json& directory : document["searchPath"]) {
    if (directory["path"] == "/nonexistent/signwright/plugins") {
      missingListed = true;
      EXPECT_EQ(directory["exists"], false);
      EXPECT_EQ(directory["origin"], "environment");
    }
  }
  EXPECT_TRUE(missingListed);
}

TEST(PluginsCommand, OnTheBuildTreeListsOnlyRealPlugins) {
  PluginPathVariable unset(nullptr);
  const auto result = runSignwright({"plugins", "--json"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const json document = json::parse(result.out);
  const fs::path bin = fs::path(SIGNWRIGHT_EXECUTABLE).parent_path();
  ASSERT_FALSE(document["searchPath"].empty());
  EXPECT_EQ(document["searchPath"][0]["path"], (bin / "plugins").string());
  EXPECT_EQ(document["searchPath"][0]["origin"], "executable");
  for (const json& plugin : document["plugins"]) {
    EXPECT_EQ(plugin["name"].get<std::string>().rfind("sw_zoo_", 0), std::string::npos)
        << plugin.dump();
  }
}

TEST(PluginsCommand, TextListsStatesAndReasons) {
  PluginPathVariable unset(nullptr);
  const auto result = runSignwright({"--plugins", kZoo.string(), "plugins"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("Search path:\n"), std::string::npos);
  EXPECT_NE(result.out.find("option      " + kZoo.string() + "\n"), std::string::npos)
      << result.out;
  const auto line = result.out.find("org.signwright.zoo.factory-throws");
  ASSERT_NE(line, std::string::npos) << result.out;
  const std::string entry = result.out.substr(line, result.out.find('\n', line) - line);
  EXPECT_NE(entry.find("importer"), std::string::npos) << entry;
  EXPECT_NE(entry.find("factory-failed"), std::string::npos) << entry;
  EXPECT_NE(result.out.find(
                "    factory failed: threw an exception: the zoo's factory throws on purpose\n"),
            std::string::npos);
  EXPECT_NE(result.out.find("(sw_zoo_orphan)"), std::string::npos);
  EXPECT_NE(result.out.find(" plugins found, "), std::string::npos);
}

TEST(PluginsCommand, NoLoadReadsOnlyMetadata) {
  PluginPathVariable unset(nullptr);
  const auto result = runSignwright({"--plugins", kZoo.string(), "plugins", "--json", "--no-load"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const json document = json::parse(result.out);
  EXPECT_EQ((*pluginNamed(document, "sw_zoo_wrong_abi"))["state"], "found");
  EXPECT_EQ((*pluginNamed(document, "sw_zoo_twin_b"))["state"], "duplicate-id");
  EXPECT_FALSE(pluginNamed(document, "sw_zoo_wrong_abi")->contains("interface"));
}

TEST(PluginsCommand, RejectsArguments) {
  const auto result = runSignwright({"plugins", "extra"});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_EQ(result.err, "signwright: plugins: takes no arguments\n");
}

// An install puts the executable in <prefix>/bin and plugins in
// <prefix>/<libdir>/signwright/plugins; the installed executable finds them relative to itself,
// wherever the prefix was moved.
TEST(PluginsCommand, AnInstalledLayoutFindsItsPlugins) {
  PluginPathVariable unset(nullptr);
  const fs::path prefix = fs::temp_directory_path() / ("sw_install_" + std::to_string(::getpid()));
  fs::remove_all(prefix);
  const fs::path pluginDir = prefix / SIGNWRIGHT_INSTALL_PLUGIN_SUBDIR;
  fs::create_directories(prefix / "bin");
  fs::create_directories(pluginDir);
  fs::copy_file(SIGNWRIGHT_EXECUTABLE, prefix / "bin" / "signwright");
  for (const char* file : {"sw_zoo_flex_notation.so", "sw_zoo_flex_notation.json"}) {
    fs::copy_file(kZoo / file, pluginDir / file);
  }
  const std::string command = "'" + (prefix / "bin" / "signwright").string() + "' plugins --json";
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  const int status = ::pclose(pipe);
  fs::remove_all(prefix);
  ASSERT_EQ(status, 0) << out;
  const json document = json::parse(out);
  const json* notation = pluginNamed(document, "sw_zoo_flex_notation");
  ASSERT_NE(notation, nullptr) << out;
  EXPECT_EQ((*notation)["state"], "loaded");
  EXPECT_EQ((*notation)["origin"], "install");
  EXPECT_EQ((*notation)["path"], (pluginDir / "sw_zoo_flex_notation.so").string());
}

}  // namespace
}  // namespace signwright::test
