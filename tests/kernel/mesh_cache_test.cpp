// The mesh cache's key and library identity (kernel/src/plugin/mesh_cache.cpp); the avatars' own
// tests read and write cache files through it (MeshCache.*, AvatarFileLevels.*).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "signwright/kernel/plugin/mesh_cache.hpp"

namespace signwright::plugin {
namespace {

int aFunctionOfThisProgram() {
  return 7;
}

TEST(MeshCacheKey, ChangesWithEveryInputAndItsOrder) {
  const auto ab = MeshCacheKey().add("a").add("b").value();
  EXPECT_EQ(ab, MeshCacheKey().add("a").add("b").value());
  EXPECT_NE(ab, MeshCacheKey().add("b").add("a").value());
  EXPECT_NE(ab, MeshCacheKey().add("ab").value()) << "each text is counted with its length";
  LevelOfDetail level;
  SkinnedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.indices = {0, 1, 2};
  level.meshes.push_back(mesh);
  const auto withMesh = MeshCacheKey().add(level).value();
  level.meshes[0].positions[2].y = 0.5f;
  EXPECT_NE(withMesh, MeshCacheKey().add(level).value());
}

TEST(MeshCacheLibraryIdentity, NamesTheFileThatHoldsTheCode) {
  const std::string identity =
      libraryIdentity(reinterpret_cast<const void*>(&aFunctionOfThisProgram));
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe");
  EXPECT_EQ(
      identity.rfind(
          program.string() + ":" + std::to_string(std::filesystem::file_size(program)) + ":", 0),
      0u)
      << identity;
  EXPECT_EQ(aFunctionOfThisProgram(), 7);
  int onTheStack = 0;
  EXPECT_EQ(libraryIdentity(&onTheStack), "unknown");
}

TEST(MeshCacheDirectory, FollowsXdgCacheHomeThenHome) {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const std::string savedXdg = xdg ? xdg : "";
  ::setenv("XDG_CACHE_HOME", "/var/cache-of-test", 1);
  EXPECT_EQ(defaultMeshCacheDirectory("avatar-x"),
            std::filesystem::path("/var/cache-of-test/signwright/avatar-x"));
  ::setenv("XDG_CACHE_HOME", "relative", 1);  // not absolute: ignored
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] == '/') {
    EXPECT_EQ(defaultMeshCacheDirectory("avatar-x"),
              std::filesystem::path(home) / ".cache" / "signwright" / "avatar-x");
  }
  if (xdg) {
    ::setenv("XDG_CACHE_HOME", savedXdg.c_str(), 1);
  } else {
    ::unsetenv("XDG_CACHE_HOME");
  }
}

}  // namespace
}  // namespace signwright::plugin
