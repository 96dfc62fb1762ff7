#pragma once
// The outline style's lines, found on the posed meshes rather than in the image: the contours
// (where the smooth surface turns from facing the camera to facing away) as line segments in world
// space, which the renderer draws as lines over the flat fills, hidden parts left out by the depth
// test. Contours follow the interpolated vertex normals, not the triangles' own normals, so that
// they run as smooth curves even on a coarse level of detail: in each triangle where
// g = dot(normal, direction to the eye) changes sign between its corners, the contour joins the
// two points on its edges where g is zero by linear interpolation (Hertzmann and Zorin 2000,
// "Illustrating smooth surfaces"). A contour in front of another part of the body (a finger over
// the palm, an arm over the chest) is found the same way as one against the background.
//
// The crossing triangles are walked from neighbour to neighbour into chains, and each chain is
// thinned where it is straight on screen (Douglas-Peucker within a tolerance in pixels): a
// thumbnail needs a few segments per contour where the mesh gives hundreds.
//
// No GL here: the renderer calls it per mesh after posing, tests call it on plain meshes.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace signwright::render {

// Where the lines are seen from.
struct ContourView {
  glm::vec3 eye{0.0f};                   // camera position (perspective)
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  // unit viewing direction (orthographic)
  bool orthographic = false;
  // Thinning: points of a chain that lie within `tolerancePixels` of the line through their
  // neighbours on screen are left out. 0 keeps every point (no projection needed).
  glm::mat4 viewProjection{1.0f};
  glm::vec2 viewportPixels{1.0f};
  float tolerancePixels = 0.0f;
};

// A triangle mesh's connectivity (which triangle lies across each edge), made once per mesh and
// kept while its indices stay the same.
class ContourMesh {
 public:
  ContourMesh() = default;
  explicit ContourMesh(std::span<const std::uint32_t> indices);

  // Appends the contour as segments (two points each) to `segments`. `positions` and `normals`
  // are per vertex of the mesh the connectivity was made from.
  void appendContours(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                      const ContourView& view, std::vector<glm::vec3>& segments) const;

  std::size_t triangleCount() const { return neighbours_.size() / 3; }

 private:
  std::vector<std::uint32_t> indices_;
  std::vector<std::int32_t> neighbours_;  // per triangle and edge k (corners k, k+1): -1 open
};

// One call for a mesh seen once (makes its connectivity each time).
void appendContours(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                    std::span<const std::uint32_t> indices, const ContourView& view,
                    std::vector<glm::vec3>& segments);

// Appends to `out` the triangles of `indices` (three each, plus `base` added to every index) that
// are not clearly turned away from the view: a triangle is left out when its own normal points
// away from the eye by more than a sliver's rounding (the GPU's culling then decides the rest
// exactly as before). Half a closed mesh is turned away; llvmpipe shades and sets up every
// triangle it is given on the calling thread before culling it.
void appendFacingTriangles(std::span<const glm::vec3> positions,
                           std::span<const std::uint32_t> indices, const ContourView& view,
                           std::uint32_t base, std::vector<std::uint32_t>& out);

// A single-sampled framebuffer's pixel grid seen through a view: where the samples (the pixel
// centres) lie.
struct SampleGrid {
  glm::mat4 viewProjection{1.0f};
  glm::vec2 viewportPixels{1.0f};
};

// As appendFacingTriangles for a single-sampled framebuffer that culls back faces
// (counter-clockwise in front): leaves out the triangles turned away on screen and those that
// cover no pixel centre of `grid` (each with a margin of 1/64 pixel for the GPU's own rounding),
// which rasterize to nothing: at a thumbnail's size most triangles are about a pixel across and
// many fall between the samples, yet each costs llvmpipe its setup and binning. What is drawn is
// the same; a triangle that reaches behind the eye is kept unless appendFacingTriangles would
// leave it out. `scratch` holds the projected vertices.
void appendSampledTriangles(std::span<const glm::vec3> positions,
                            std::span<const std::uint32_t> indices, const ContourView& view,
                            const SampleGrid& grid, std::uint32_t base,
                            std::vector<glm::vec3>& scratch, std::vector<std::uint32_t>& out);

// Appends the twelve edges of an axis-aligned box (the environment box's corners and floor lines).
void appendBoxEdges(glm::vec3 minimum, glm::vec3 maximum, std::vector<glm::vec3>& segments);

}  // namespace signwright::render
