// Where plugins are looked for: next to the executable, the install prefix,
// $SIGNWRIGHT_PLUGIN_PATH, --plugins, in that order and each directory once.
#include "signwright/plugin_host/search_path.hpp"

#include <unistd.h>

#include <gtest/gtest.h>

namespace signwright::plugin {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> describe(const std::vector<SearchDirectory>& path) {
  std::vector<std::string> lines;
  for (const SearchDirectory& directory : path) {
    lines.push_back(std::string(originName(directory.origin)) + " " + directory.path.string());
  }
  return lines;
}

TEST(PluginSearchPath, FollowsTheDocumentedOrder) {
  SearchPathInputs inputs;
  inputs.executable = "/opt/sw/bin/signwright";
  inputs.environment = "/env/one::/env/two/";
  inputs.options = {"/cli/plugins"};
  inputs.includeInstallPrefix = false;
  EXPECT_EQ(
      describe(pluginSearchPath(inputs)),
      (std::vector<std::string>{
          "executable /opt/sw/bin/plugins", "install /opt/sw/" SIGNWRIGHT_INSTALL_PLUGIN_SUBDIR,
          "environment /env/one", "environment /env/two", "option /cli/plugins"}));
}

TEST(PluginSearchPath, IncludesTheConfiguredPrefix) {
  SearchPathInputs inputs;
  const auto path = pluginSearchPath(inputs);
  ASSERT_EQ(path.size(), 1u);
  EXPECT_EQ(path[0].origin, SearchOrigin::Install);
  EXPECT_EQ(path[0].path, installedPluginDirectory());
  EXPECT_TRUE(installedPluginDirectory().is_absolute());
}

TEST(PluginSearchPath, NamesEachDirectoryOnceAndMakesPathsAbsolute) {
  const fs::path root = fs::temp_directory_path() / ("sw_search_" + std::to_string(::getpid()));
  fs::create_directories(root / "real");
  fs::create_directory_symlink(root / "real", root / "link");
  SearchPathInputs inputs;
  inputs.includeInstallPrefix = false;
  inputs.environment = (root / "real").string() + ":" + (root / "link").string();
  inputs.options = {(root / "real" / ".").string(), "relative/dir", (root / "missing").string()};
  const auto path = pluginSearchPath(inputs);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[0].path, root / "real");
  EXPECT_TRUE(path[0].exists);
  EXPECT_EQ(path[1].path, fs::current_path() / "relative/dir");
  EXPECT_EQ(path[2].path, root / "missing");
  EXPECT_FALSE(path[2].exists);
  fs::remove_all(root);
}

TEST(PluginSearchPath, OfThisProcessStartsNextToItsExecutable) {
  const auto inputs = processSearchPathInputs({"/extra"});
  ASSERT_FALSE(inputs.executable.empty());
  EXPECT_EQ(inputs.executable.filename(), "plugin_interface_tests");
  EXPECT_EQ(inputs.options, std::vector<std::string>{"/extra"});
  const auto path = pluginSearchPath(inputs);
  EXPECT_EQ(path.front().path, inputs.executable.parent_path() / "plugins");
  EXPECT_EQ(path.back().path, "/extra");
}

}  // namespace
}  // namespace signwright::plugin
