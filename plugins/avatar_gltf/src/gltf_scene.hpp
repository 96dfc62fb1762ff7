#pragma once
// A glTF 2.0 file (.glb, .gltf, .vrm) read into the body model's terms: every node of the scene a
// joint (parents first, names made unique), every triangle primitive a skinned mesh in the rest
// pose's model space (skinned primitives through their skin, rigid ones bound to their node), the
// morph targets with their names, and the document's JSON for the extensions (VRM) it carries.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::avatar {

struct GltfScene {
  plugin::BodySkeleton skeleton;  // rest locals from the file; inverse binds not yet set
  std::vector<int> jointOfNode;   // glTF node index -> joint index, -1 outside the scene
  std::vector<plugin::SkinnedMesh> meshes;
  std::vector<plugin::MorphTarget> morphTargets;
  std::vector<std::string> morphNames;  // unique, in first-seen order
  nlohmann::json document;              // the file's JSON (extensions, extras)
  std::size_t triangles = 0;
};

// Reads the file whole; an error says what is wrong with it.
Result<GltfScene> readGltfScene(const std::filesystem::path& file);

// The world (model-space) matrix of every joint at the skeleton's rest.
std::vector<glm::mat4> restWorld(const plugin::BodySkeleton& skeleton);

}  // namespace signwright::avatar
