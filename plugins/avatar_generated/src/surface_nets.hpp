#pragma once
// Meshing a shape program: naive surface nets (one vertex per grid cell that the surface crosses,
// one quad per crossed grid edge), with every vertex then projected onto the surface along the
// field's gradient and its normal taken from the gradient. The grid is split into blocks; each
// block keeps the primitives whose bounds reach it, and a block whose centre is farther from the
// surface than its size is never sampled, so the cost follows the surface area, not the volume.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "signed_distance.hpp"

namespace signwright::avatar {

struct MeshDomain {
  std::vector<Primitive> primitives;
  glm::vec3 minimum{0.0f};  // the box that is meshed, metres
  glm::vec3 maximum{0.0f};
  float cellSize = 0.005f;  // metres
};

// Spatial lookup of the primitives near a point, in blocks of the domain's grid.
class PrimitiveBlocks {
 public:
  PrimitiveBlocks(const MeshDomain& domain, int blockCells, float margin);
  // Indices (increasing) of the primitives whose bounds, grown by the margin, reach the block
  // holding `p` (clamped into the domain).
  std::span<const std::uint16_t> near(glm::vec3 p) const;
  std::span<const std::uint16_t> block(int bx, int by, int bz) const;
  int blocksX() const { return counts_[0]; }
  int blocksY() const { return counts_[1]; }
  int blocksZ() const { return counts_[2]; }
  float blockSize() const { return blockSize_; }
  glm::vec3 origin() const { return origin_; }

 private:
  glm::vec3 origin_{0.0f};
  float blockSize_ = 0.0f;
  int counts_[3] = {0, 0, 0};
  std::vector<std::uint32_t> begin_;  // per block, into indices_
  std::vector<std::uint16_t> indices_;
};

struct SurfaceMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;  // counter-clockwise seen from outside
};

// Meshes the domain's field. Components smaller than `keepFraction` of the largest one (stray
// specks that carving leaves) are dropped.
SurfaceMesh meshSurface(const MeshDomain& domain, float keepFraction = 0.02f);

// Moves every vertex onto the domain's surface (Newton steps along the gradient, at most
// `maxStep` metres) and takes its normal from the gradient there.
void projectToSurface(SurfaceMesh& mesh, const MeshDomain& domain, float maxStep);

// How far the triangles of `mesh` lie from the domain's surface at most, metres: the field's
// distance to first order, |f| / |grad f|, at each triangle's centre and edge midpoints (its
// corners lie on the surface after projectToSurface).
float surfaceDeviation(const SurfaceMesh& mesh, const MeshDomain& domain);

// The field's gradient at p by central differences (not normalised).
glm::vec3 fieldGradient(std::span<const Primitive> primitives,
                        std::span<const std::uint16_t> active, glm::vec3 p, float step);

}  // namespace signwright::avatar
