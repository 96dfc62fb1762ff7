#pragma once
// Shared by the avatar and renderer tests: one generated avatar per character for the whole test
// program (generating the meshes takes a moment), and small mesh helpers.

#include <string>
#include <string_view>

#include <glm/mat4x4.hpp>

#include "signwright/avatar_generated/generated_avatar.hpp"
#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/posture.hpp"

namespace signwright::test {

// The generated avatar with `character` selected, made once and kept.
avatar::GeneratedAvatar& generatedAvatar(std::string_view character = "adult-male-medium");

// Index of the mesh called `name` in a level of detail (fails the test when absent).
std::size_t meshIndex(const plugin::LevelOfDetail& level, std::string_view name);

// Index of the joint called `name` in the avatar's skeleton.
int jointIndex(const plugin::BodySkeleton& skeleton, std::string_view name);

// The joint whose weight is largest at vertex `v`.
std::uint16_t dominantJoint(const plugin::SkinnedMesh& mesh, std::size_t v);

// A posture with the right palm placed by arm IK in the body frame, facing `normal`, fingers
// along `fingers`; computed fields filled.
Posture armAt(glm::vec3 palm, glm::vec3 normal, glm::vec3 fingers, Side side = Side::Right);

}  // namespace signwright::test
