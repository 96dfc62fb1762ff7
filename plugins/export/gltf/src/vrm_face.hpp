#pragma once
// The face of a VRM 1.0 file: preset expressions made from the body model's own morph targets
// (each preset is the morph weights the body model gives a posture that asks for it, README.md)
// and a bone lookAt on the eye bones whose range maps turn the eyes as far as the canonical gaze.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::exporting::gltf {

// A mesh node of the file with morph targets: per target of its mesh, the index of its name in
// the body model's morphTargetNames().
struct MorphNode {
  int node = 0;
  std::vector<std::size_t> nameIndex;
};

// VRMC_vrm.expressions: {"preset": {...}}; empty when no preset moves any target.
Result<nlohmann::ordered_json> vrmExpressions(const plugin::BodyModel& model,
                                              std::span<const MorphNode> nodes);

// VRMC_vrm.lookAt for the humanoid `bones` ({"head": {"node": n}, ...}) of `skeleton` (node j is
// joint j); null when the file has no eye bones.
nlohmann::ordered_json vrmLookAt(const plugin::BodySkeleton& skeleton,
                                 const nlohmann::ordered_json& bones);

}  // namespace signwright::exporting::gltf
