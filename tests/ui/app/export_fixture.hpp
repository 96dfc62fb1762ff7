#pragma once
// The export tests' fixture (export_test.cpp, export_drawn_test.cpp): the test zoo's exporters,
// stick figure and CPU dots renderer loaded by the real plugin loader, a fresh folder per test.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <sstream>

#include "folder_names.hpp"
#include "signwright/app/export.hpp"
#include "signwright/kernel/forward_kinematics.hpp"

namespace signwright::app::test_export {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using signwright::test::namesIn;

inline constexpr const char* kZooExporter = "org.signwright.zoo.csv-exporter";
inline constexpr const char* kStickFigure = "org.signwright.zoo.stick-figure";
inline constexpr const char* kDots = "org.signwright.zoo.dots";

// The plugins of one folder, loaded.
inline std::unique_ptr<plugin::PluginRegistry> registryIn(const char* folder) {
  plugin::SearchPathInputs inputs;
  inputs.options = {folder};
  inputs.includeInstallPrefix = false;
  auto registry = std::make_unique<plugin::PluginRegistry>(plugin::pluginSearchPath(inputs));
  registry->discover();
  registry->loadAll();
  return registry;
}

inline std::unique_ptr<plugin::PluginRegistry> zooRegistry() {
  return registryIn(SIGNWRIGHT_PLUGIN_ZOO_DIR);
}

inline std::string contentsOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class ExportFlow : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "signwright-export-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    folder_ = pattern;
    registry_ = zooRegistry();
    settings_.bodyModel = kStickFigure;
    settings_.renderer = kDots;
    settings_.width = 64;
    settings_.height = 48;
    settings_.fps = 10.0;
  }
  void TearDown() override { fs::remove_all(folder_); }

  ExportPlan plan(const std::string& out, const Json& options = Json::object()) {
    auto planned = planExport(*registry_, out, options);
    EXPECT_TRUE(planned) << planned.error().message;
    return planned ? *planned : ExportPlan{};
  }

  // A posture whose right elbow bends a little more each frame, so the frames differ.
  std::vector<Posture> bendingFrames(std::size_t count) const {
    std::vector<Posture> frames;
    for (std::size_t f = 0; f < count; ++f) {
      Posture posture = Posture::neutral();
      posture[Dof::rForearm_bendA] = 10.0f + 8.0f * static_cast<float>(f);
      fillComputedFields(posture);
      frames.push_back(posture);
    }
    return frames;
  }

  fs::path folder_;
  std::unique_ptr<plugin::PluginRegistry> registry_;
  ExportSettings settings_;
};

}  // namespace signwright::app::test_export
