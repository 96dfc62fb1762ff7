#pragma once
// From a meshed surface to a skinned, coloured mesh: every vertex is shared between the
// primitives nearest to it (softly, so there is no seam where one primitive's surface meets the
// next), takes the joints those primitives belong to, and then has its weight spread across each
// nearby joint by the body plan's blend rules (the border clusters between parts). Colours come
// from the same sharing (a region per primitive) with paint on top.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "avatar_rig.hpp"
#include "body_plan.hpp"
#include "character_pool.hpp"
#include "surface_nets.hpp"

namespace signwright::avatar {

struct AvatarMesh {
  std::string name;
  std::string material;
  std::vector<glm::vec3> positions;  // model space, bind pose
  std::vector<glm::vec3> normals;
  std::vector<glm::vec4> colours;  // linear RGBA
  std::vector<std::array<std::uint16_t, 4>> joints;
  std::vector<glm::vec4> weights;
  std::vector<std::uint32_t> indices;
  float deviation = 0.0f;  // metres from the finest level's surface (plugin::SkinnedMesh)
};

// The colour a region takes for a character.
glm::vec3 regionColour(Region region, const Palette& palette);

// A label per vertex of the region its colour comes from (the nearest primitive's, or a paint's
// that covers it), so that simplification keeps the borders between regions.
std::vector<std::uint32_t> regionLabels(const SurfaceMesh& surface, const DomainPlan& domain);

AvatarMesh attributeMesh(const SurfaceMesh& surface, const DomainPlan& domain,
                         const std::vector<BlendJoint>& blends, const Palette& palette);

// The mirror image (x -> -x) of a right-side mesh, carried by the left side's joints.
AvatarMesh mirrorToLeft(const AvatarMesh& right, const AvatarRig& rig, std::string name);

// An eyeball around the eye joint: sclera, iris (the character's eye colour) and pupil, the
// cornea bulging slightly over the iris; looking along +Z at bind.
AvatarMesh eyeballMesh(const AvatarRig& rig, Side side, const Palette& palette, float radius,
                       int rings, int segments);

}  // namespace signwright::avatar
