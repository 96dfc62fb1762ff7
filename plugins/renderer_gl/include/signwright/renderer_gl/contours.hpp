#pragma once
// The outline style's lines, found on the posed meshes rather than in the image: the contours
// (where the smooth surface turns from facing the camera to facing away) as line segments in world
// space, which the renderer draws as lines over the flat fills, hidden parts left out by the depth
// test. Contours follow the interpolated vertex normals, not the triangles' own normals, so that
// they run as smooth curves even on a coarse level of detail: in each triangle where
// g = dot(normal, direction to the eye) changes sign between its corners, the segment joins the
// two points on its edges where g is zero by linear interpolation (Hertzmann and Zorin 2000,
// "Illustrating smooth surfaces"). A contour in front of another part of the body (a finger over
// the palm, an arm over the chest) is found the same way as one against the background.
//
// No GL here: the renderer calls it per mesh after posing, tests call it on plain meshes.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace signwright::render {

// Where the lines are seen from.
struct ContourView {
  glm::vec3 eye{0.0f};                     // camera position (perspective)
  glm::vec3 forward{0.0f, 0.0f, -1.0f};    // unit viewing direction (orthographic)
  bool orthographic = false;
};

// Appends the contour of one triangle mesh as segments (two points each) to `segments`.
// `positions` and `normals` are per vertex, `indices` three per triangle.
void appendContours(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                    std::span<const std::uint32_t> indices, const ContourView& view,
                    std::vector<glm::vec3>& segments);

// Appends the twelve edges of an axis-aligned box (the environment box's corners and floor lines).
void appendBoxEdges(glm::vec3 minimum, glm::vec3 maximum, std::vector<glm::vec3>& segments);

}  // namespace signwright::render
