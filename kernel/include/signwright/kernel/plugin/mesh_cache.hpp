#pragma once
// A disk cache of a body model's levels of detail, for plugins whose meshes take long to make
// (the generated avatar meshes signed distance fields; an avatar file's coarser levels are
// simplified from its meshes) and take milliseconds to read back.
//
// One file per avatar, named by a key that hashes everything the meshes depend on: the cache
// format, what the plugin adds (its documents, the file's meshes) and the identity (path, size,
// modification time) of the library that made them, so a rebuilt plugin never reads meshes an
// older one made. A file that is short, corrupt (checksum) or for another key is ignored and
// replaced. Writes go to a temporary file renamed into place, so two processes that make the
// same meshes at once leave one whole file. The cache is an optimisation: when it cannot be read
// or written, the plugin makes the meshes as before.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "signwright/kernel/plugin/body_model.hpp"

namespace signwright::plugin {

// The default cache folder of a plugin: $XDG_CACHE_HOME/signwright/<folder>, else
// $HOME/.cache/signwright/<folder>; nothing when neither variable is set.
std::optional<std::filesystem::path> defaultMeshCacheDirectory(std::string_view folder);

// The library (or program) whose code holds `address`: "path:size:modification time" from the
// process's own mappings, "unknown" when it cannot be told.
std::string libraryIdentity(const void* address);

// A cache key: FNV-1a 64 over the cache format and everything added, in order.
class MeshCacheKey {
 public:
  MeshCacheKey();
  MeshCacheKey& add(std::string_view text);
  // A level's meshes and morph targets, as the cache file stores them.
  MeshCacheKey& add(const LevelOfDetail& level);
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_;
};

// <directory>/<name>-<key in hex>.mesh
std::filesystem::path meshCacheFile(const std::filesystem::path& directory, std::string_view name,
                                    std::uint64_t key);

// The levels stored under `key`, or nothing when the file is missing, damaged or for another key.
std::optional<std::vector<LevelOfDetail>> readMeshCache(const std::filesystem::path& file,
                                                        std::uint64_t key);

// Writes atomically; false when the folder or file cannot be written.
bool writeMeshCache(const std::filesystem::path& file, std::uint64_t key,
                    const std::vector<LevelOfDetail>& levels);

}  // namespace signwright::plugin
