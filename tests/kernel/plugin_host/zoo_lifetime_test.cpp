// Lifetimes across the boundary: a plugin's library stays mapped while any object it made lives,
// even after the registry is gone, and a plugin in use is not unloaded.
#include <gtest/gtest.h>

#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/plugin/notation_system.hpp"
#include "signwright/kernel/plugin/renderer.hpp"
#include "zoo_test_support.hpp"

namespace signwright::plugin::test {
namespace {

TEST(PluginObject, OutlivesTheRegistryThatMadeIt) {
  const auto library = zooLibrary("sw_zoo_flex_notation");
  ASSERT_FALSE(isMapped(library));
  PluginPtr<NotationSystem> notation;
  std::shared_ptr<NotationSystem> shared;
  {
    auto registry = zooRegistry();
    auto made = registry->create<NotationSystem>("org.signwright.zoo.flex");
    ASSERT_TRUE(made.ok()) << made.error().message;
    notation = std::move(made).value();
    auto instance = registry->instance<NotationSystem>("org.signwright.zoo.flex");
    ASSERT_TRUE(instance.ok());
    shared = std::move(instance).value();
  }
  // The registry is gone; its plugins' code is still there for the objects that need it.
  ASSERT_TRUE(isMapped(library));
  auto document = notation->parse("I4");
  ASSERT_TRUE(document.ok()) << document.error().message;
  EXPECT_EQ(shared->format(*document).value(), "T0 I4 M0 R0 P0");
  notation.reset();
  EXPECT_TRUE(isMapped(library)) << "the shared instance still holds the library";
  shared.reset();
  EXPECT_FALSE(isMapped(library)) << "the last object let the library go";
}

TEST(PluginObject, ConvertedToSharedPtrKeepsTheLibrary) {
  const auto library = zooLibrary("sw_zoo_stick_figure");
  std::shared_ptr<BodyModel> model;
  {
    auto registry = zooRegistry();
    model = registry->create<BodyModel>("org.signwright.zoo.stick-figure").value();
  }
  ASSERT_TRUE(isMapped(library));
  EXPECT_EQ(model->jointCount(), 4u);
  model.reset();
  EXPECT_FALSE(isMapped(library));
}

TEST(PluginUnload, IsRefusedWhileAnObjectLives) {
  const auto library = zooLibrary("sw_zoo_flex_notation");
  auto registry = zooRegistry();
  auto notation = registry->create<NotationSystem>("org.signwright.zoo.flex").value();
  EXPECT_EQ(registry->objectsInUse("org.signwright.zoo.flex"), 1u);
  EXPECT_EQ(registry->unload("org.signwright.zoo.flex").error().message,
            "plugin 'org.signwright.zoo.flex' is in use by 1 object; it stays loaded");
  EXPECT_EQ(registry->find("org.signwright.zoo.flex")->state, PluginState::Loaded);
  EXPECT_TRUE(isMapped(library));
  EXPECT_EQ(notation->info().id, "zoo-flex");

  notation.reset();
  EXPECT_EQ(registry->objectsInUse("org.signwright.zoo.flex"), 0u);
  ASSERT_TRUE(registry->unload("org.signwright.zoo.flex").ok());
  EXPECT_EQ(registry->find("org.signwright.zoo.flex")->state, PluginState::Found);
  EXPECT_FALSE(isMapped(library));
  EXPECT_EQ(registry->create<NotationSystem>("org.signwright.zoo.flex").error().message,
            "plugin 'org.signwright.zoo.flex' is not loaded (found)");

  // Loading again brings it back.
  registry->loadAll();
  EXPECT_EQ(registry->find("org.signwright.zoo.flex")->state, PluginState::Loaded);
  EXPECT_TRUE(registry->create<NotationSystem>("org.signwright.zoo.flex").ok());
}

TEST(PluginUnload, CountsAHeldSharedInstanceAsInUse) {
  auto registry = zooRegistry();
  auto shared = registry->instance<NotationSystem>("org.signwright.zoo.flex").value();
  auto second = shared;
  EXPECT_EQ(registry->objectsInUse("org.signwright.zoo.flex"), 2u);
  EXPECT_EQ(registry->unload("org.signwright.zoo.flex").error().message,
            "plugin 'org.signwright.zoo.flex' is in use by 2 objects; it stays loaded");
  shared.reset();
  second.reset();
  EXPECT_TRUE(registry->unload("org.signwright.zoo.flex").ok());
}

TEST(PluginUnload, IsRefusedWhileALoadedPluginDependsOnIt) {
  auto registry = zooRegistry();
  EXPECT_EQ(registry->unload("org.signwright.zoo.stick-figure").error().message,
            "plugin 'org.signwright.zoo.stick-figure' is needed by 'org.signwright.zoo.dots'; it "
            "stays loaded");
  ASSERT_TRUE(registry->unload("org.signwright.zoo.dots").ok());
  EXPECT_TRUE(registry->unload("org.signwright.zoo.stick-figure").ok());
  EXPECT_FALSE(isMapped(zooLibrary("sw_zoo_stick_figure")));
}

TEST(PluginUnload, OfAPluginThatIsNotLoadedSaysWhy) {
  auto registry = zooRegistry();
  EXPECT_EQ(
      registry->unload("org.signwright.zoo.factory-throws").error().message,
      "plugin 'org.signwright.zoo.factory-throws' is not loaded (factory-failed: factory failed: "
      "threw an exception: the zoo's factory throws on purpose)");
}

TEST(PluginRegistry, DestroyedUnloadsEveryLibraryNothingHolds) {
  {
    auto registry = zooRegistry();
    EXPECT_TRUE(isMapped(zooLibrary("sw_zoo_dots_renderer")));
    EXPECT_TRUE(isMapped(zooLibrary("sw_zoo_stick_figure")));
  }
  EXPECT_FALSE(isMapped(zooLibrary("sw_zoo_dots_renderer")));
  EXPECT_FALSE(isMapped(zooLibrary("sw_zoo_stick_figure")));
}

TEST(PluginRegistry, DiscoveringAgainKeepsLoadedPlugins) {
  auto registry = zooRegistry();
  auto notation = registry->instance<NotationSystem>("org.signwright.zoo.flex").value();
  registry->discover();
  EXPECT_EQ(registry->find("org.signwright.zoo.flex")->state, PluginState::Loaded);
  EXPECT_EQ(registry->find("sw_zoo_wrong_abi")->state, PluginState::Found);
  registry->loadAll();
  EXPECT_EQ(registry->find("sw_zoo_wrong_abi")->state, PluginState::WrongAbi);
  EXPECT_EQ(registry->find("sw_zoo_twin_b")->state, PluginState::DuplicateId);
  EXPECT_EQ(registry->instance<NotationSystem>("org.signwright.zoo.flex").value(), notation);
}

}  // namespace
}  // namespace signwright::plugin::test
