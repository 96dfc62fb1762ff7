// The plugin choice rule (ui/app/plugin_choice.hpp) against the real plugins of the build and the
// test zoo, which has a second body model (a stick figure) and a second renderer (dots).
#include "signwright/app/plugin_choice.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace signwright::app {
namespace {

constexpr const char* kStickFigure = "org.signwright.zoo.stick-figure";
constexpr const char* kDots = "org.signwright.zoo.dots";

std::unique_ptr<plugin::PluginRegistry> registryOf(std::vector<std::string> folders) {
  plugin::SearchPathInputs inputs;
  inputs.options = std::move(folders);
  inputs.includeInstallPrefix = false;
  auto registry = std::make_unique<plugin::PluginRegistry>(plugin::pluginSearchPath(inputs));
  registry->discover();
  registry->loadAll();
  return registry;
}

TEST(PluginChoice, ThePreferredPluginWinsOverOneLoadedBeforeIt) {
  // The zoo's folder comes first, so its plugins load first.
  auto registry = registryOf({SIGNWRIGHT_PLUGIN_ZOO_DIR, SIGNWRIGHT_PLUGIN_DIR});
  const auto renderers = registry->loaded(plugin::PluginKind::Renderer);
  ASSERT_GE(renderers.size(), 2u);
  ASSERT_EQ(renderers.front(), kDots);
  auto renderer = choosePlugin(*registry, plugin::PluginKind::Renderer, std::nullopt);
  ASSERT_TRUE(renderer) << renderer.error().message;
  EXPECT_EQ(*renderer, kPreferredRenderer);
  auto body = choosePlugin(*registry, plugin::PluginKind::BodyModel, std::nullopt);
  ASSERT_TRUE(body) << body.error().message;
  EXPECT_EQ(*body, kPreferredBodyModel);
}

TEST(PluginChoice, WhatThePersonAskedForWins) {
  auto registry = registryOf({SIGNWRIGHT_PLUGIN_DIR, SIGNWRIGHT_PLUGIN_ZOO_DIR});
  auto renderer = choosePlugin(*registry, plugin::PluginKind::Renderer, std::string(kDots));
  ASSERT_TRUE(renderer) << renderer.error().message;
  EXPECT_EQ(*renderer, kDots);
  auto body = choosePlugin(*registry, plugin::PluginKind::BodyModel, std::string(kStickFigure));
  ASSERT_TRUE(body) << body.error().message;
  EXPECT_EQ(*body, kStickFigure);
}

TEST(PluginChoice, WithoutThePreferredPluginTheFirstLoadedOneIsUsed) {
  auto registry = registryOf({SIGNWRIGHT_PLUGIN_ZOO_DIR});
  auto renderer = choosePlugin(*registry, plugin::PluginKind::Renderer, std::nullopt);
  ASSERT_TRUE(renderer) << renderer.error().message;
  EXPECT_EQ(*renderer, kDots);
  auto body = choosePlugin(*registry, plugin::PluginKind::BodyModel, std::nullopt);
  ASSERT_TRUE(body) << body.error().message;
  EXPECT_EQ(*body, kStickFigure);
}

TEST(PluginChoice, AnIdThatIsNotALoadedPluginOfTheKindIsRefusedWithWhatIsLoaded) {
  auto registry = registryOf({SIGNWRIGHT_PLUGIN_DIR, SIGNWRIGHT_PLUGIN_ZOO_DIR});
  auto unknown = choosePlugin(*registry, plugin::PluginKind::Renderer, std::string("org.x.none"));
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("no loaded renderer plugin 'org.x.none'"),
            std::string::npos)
      << unknown.error().message;
  EXPECT_NE(unknown.error().message.find(kPreferredRenderer), std::string::npos);
  EXPECT_NE(unknown.error().message.find(kDots), std::string::npos);
  // A body model asked for as a renderer is not one.
  auto wrongKind =
      choosePlugin(*registry, plugin::PluginKind::Renderer, std::string(kPreferredBodyModel));
  EXPECT_FALSE(wrongKind);
}

TEST(PluginChoice, NoPluginOfTheKindIsAnError) {
  auto registry = registryOf({});
  auto renderer = choosePlugin(*registry, plugin::PluginKind::Renderer, std::nullopt);
  ASSERT_FALSE(renderer);
  EXPECT_EQ(renderer.error().message, "no renderer plugin is loaded (see 'signwright plugins')");
  EXPECT_EQ(preferredPlugin(plugin::PluginKind::Exporter), "");
}

}  // namespace
}  // namespace signwright::app
