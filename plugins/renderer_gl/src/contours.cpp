#include "signwright/renderer_gl/contours.hpp"

#include <glm/geometric.hpp>

namespace signwright::render {
namespace {

// The point on the edge (a, b) where g, linear along it, is zero (g(a) and g(b) differ in sign).
glm::vec3 zeroOn(const glm::vec3& a, const glm::vec3& b, float ga, float gb) {
  const float t = ga / (ga - gb);
  return a + t * (b - a);
}

}  // namespace

void appendContours(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                    std::span<const std::uint32_t> indices, const ContourView& view,
                    std::vector<glm::vec3>& segments) {
  // g per vertex: positive where the surface faces the eye. A thread-local scratch buffer keeps
  // this free of allocations after the first call.
  thread_local std::vector<float> g;
  g.resize(positions.size());
  if (view.orthographic) {
    for (std::size_t v = 0; v < positions.size(); ++v) g[v] = -glm::dot(normals[v], view.forward);
  } else {
    for (std::size_t v = 0; v < positions.size(); ++v) {
      g[v] = glm::dot(normals[v], view.eye - positions[v]);
    }
  }
  // g == 0 counts as facing the eye, so that a zero corner is not a crossing on both its edges.
  const std::size_t triangles = indices.size() / 3;
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint32_t i0 = indices[3 * t], i1 = indices[3 * t + 1], i2 = indices[3 * t + 2];
    const float g0 = g[i0], g1 = g[i1], g2 = g[i2];
    const bool f0 = g0 >= 0.0f, f1 = g1 >= 0.0f, f2 = g2 >= 0.0f;
    if (f0 == f1 && f1 == f2) continue;
    // The corner alone on its side: the contour crosses its two edges.
    std::uint32_t lone, x, y;
    float gl, gx, gy;
    if (f0 != f1 && f0 != f2) {
      lone = i0, x = i1, y = i2, gl = g0, gx = g1, gy = g2;
    } else if (f1 != f0 && f1 != f2) {
      lone = i1, x = i0, y = i2, gl = g1, gx = g0, gy = g2;
    } else {
      lone = i2, x = i0, y = i1, gl = g2, gx = g0, gy = g1;
    }
    segments.push_back(zeroOn(positions[lone], positions[x], gl, gx));
    segments.push_back(zeroOn(positions[lone], positions[y], gl, gy));
  }
}

void appendBoxEdges(glm::vec3 minimum, glm::vec3 maximum, std::vector<glm::vec3>& segments) {
  auto corner = [&](int i) {
    return glm::vec3((i & 1) ? maximum.x : minimum.x, (i & 2) ? maximum.y : minimum.y,
                     (i & 4) ? maximum.z : minimum.z);
  };
  // Corners i and j share an edge when their indices differ in one bit.
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if ((i & bit) != 0) continue;
      segments.push_back(corner(i));
      segments.push_back(corner(i | bit));
    }
  }
}

}  // namespace signwright::render
