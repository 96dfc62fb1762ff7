// The outline style's contours (signwright/renderer_gl/contours.hpp) on plain meshes and on the
// posed avatar, and the posed normals they are found from.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "avatar_test_support.hpp"
#include "signwright/renderer_gl/contours.hpp"
#include "signwright/renderer_gl/posed_body.hpp"

namespace signwright {
namespace {

using test::generatedAvatar;

// Per vertex, the angle (degrees) between its normal and the area-weighted normal of the triangles
// around it.
std::vector<float> normalDeviation(std::span<const glm::vec3> positions,
                                   std::span<const glm::vec3> normals,
                                   std::span<const std::uint32_t> indices) {
  std::vector<glm::vec3> faces(positions.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::vec3 a = positions[indices[t]], b = positions[indices[t + 1]],
                    c = positions[indices[t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    for (int k = 0; k < 3; ++k) faces[indices[t + k]] += n;
  }
  std::vector<float> out(positions.size(), 0.0f);
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const float length = glm::length(faces[v]);
    if (length <= 0.0f) continue;
    const float c = std::clamp(glm::dot(faces[v] / length, normals[v]), -1.0f, 1.0f);
    out[v] = std::acos(c) * 180.0f / std::numbers::pi_v<float>;
  }
  return out;
}

// A UV sphere of radius r about c: rings x segments quads, two triangles each.
struct Sphere {
  std::vector<glm::vec3> positions, normals;
  std::vector<std::uint32_t> indices;
};
Sphere sphere(glm::vec3 c, float r, int rings, int segments) {
  Sphere s;
  for (int i = 0; i <= rings; ++i) {
    const float theta =
        std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(rings);
    for (int j = 0; j <= segments; ++j) {
      const float phi =
          2.0f * std::numbers::pi_v<float> * static_cast<float>(j) / static_cast<float>(segments);
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                        std::sin(theta) * std::sin(phi));
      s.normals.push_back(n);
      s.positions.push_back(c + r * n);
    }
  }
  // The seam (j = segments) is the first column again, so that the surface is closed across it.
  const auto at = [&](int i, int j) {
    return static_cast<std::uint32_t>(i * (segments + 1) + j % segments);
  };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      s.indices.insert(s.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      s.indices.insert(s.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return s;
}

render::ContourView orthographicAlong(glm::vec3 forward) {
  render::ContourView view;
  view.orthographic = true;
  view.forward = forward;
  return view;
}

// Seen along -z, a sphere's contour is its equator in the plane z = c.z: a closed circle of
// radius r, with segments all the way round.
TEST(Contours, OfASphereSeenOrthographicallyAreItsRimCircle) {
  const glm::vec3 centre(0.1f, 0.2f, -0.3f);
  const float radius = 0.05f;
  const Sphere s = sphere(centre, radius, 24, 48);
  render::ContourView view = orthographicAlong(glm::vec3(0.0f, 0.0f, -1.0f));
  std::vector<glm::vec3> segments;
  render::appendContours(s.positions, s.normals, s.indices, view, segments);
  ASSERT_EQ(segments.size() % 2, 0u);
  ASSERT_GE(segments.size() / 2, 48u);
  std::vector<bool> sectors(36, false);
  for (const glm::vec3& p : segments) {
    EXPECT_NEAR(p.z, centre.z, 0.1f * radius);
    EXPECT_NEAR(glm::length(glm::vec2(p - centre)), radius, 0.02f * radius);
    const float angle = std::atan2(p.y - centre.y, p.x - centre.x);
    const int sector = static_cast<int>((angle + std::numbers::pi_v<float>) /
                                        (2.0f * std::numbers::pi_v<float>)*36.0f);
    sectors[static_cast<std::size_t>(std::clamp(sector, 0, 35))] = true;
  }
  for (std::size_t i = 0; i < sectors.size(); ++i) EXPECT_TRUE(sectors[i]) << "sector " << i;
}

// In perspective, the contour is where the lines of sight graze the sphere: at each contour point
// the normal is at right angles to the direction to the eye, and the circle is smaller than the
// equator.
TEST(Contours, OfASphereInPerspectiveAreWhereTheLinesOfSightGrazeIt) {
  const glm::vec3 centre(0.0f, 1.2f, 0.0f);
  const float radius = 0.1f;
  const Sphere s = sphere(centre, radius, 32, 64);
  render::ContourView view;
  view.eye = glm::vec3(0.0f, 1.2f, 0.5f);
  std::vector<glm::vec3> segments;
  render::appendContours(s.positions, s.normals, s.indices, view, segments);
  ASSERT_GE(segments.size() / 2, 64u);
  for (const glm::vec3& p : segments) {
    const glm::vec3 n = glm::normalize(p - centre);
    EXPECT_LT(std::fabs(glm::dot(n, glm::normalize(view.eye - p))), 0.03f);
    EXPECT_GT(p.z, centre.z + 0.01f);  // nearer the eye than the equator
  }
  // Moving the eye moves the contour with it: nothing is found twice or kept from before.
  const std::size_t first = segments.size();
  view.eye = glm::vec3(0.5f, 1.2f, 0.0f);
  render::appendContours(s.positions, s.normals, s.indices, view, segments);
  ASSERT_GT(segments.size(), first);
  for (std::size_t i = first; i < segments.size(); ++i) EXPECT_GT(segments[i].x, 0.01f);
}

// The contour is walked into chains: the segments of a sphere's rim join end to end into one closed
// loop. Thinned within a tolerance on screen, the loop keeps its shape with far fewer segments.
TEST(Contours, AreChainedIntoLoopsAndThinnedWithinTheirTolerance) {
  const glm::vec3 centre(0.0f, 0.0f, -1.0f);
  const float radius = 0.2f;
  const Sphere s = sphere(centre, radius, 48, 96);
  // From above: the equator, away from the poles.
  render::ContourView view = orthographicAlong(glm::vec3(0.0f, -1.0f, 0.0f));
  std::vector<glm::vec3> full;
  render::appendContours(s.positions, s.normals, s.indices, view, full);
  ASSERT_GE(full.size() / 2, 96u);
  for (std::size_t i = 2; i < full.size(); i += 2) EXPECT_EQ(full[i], full[i - 1]) << i;
  EXPECT_EQ(full.back(), full.front());
  // Seen 100 pixels across the sphere, a quarter-pixel tolerance.
  // (x, z) on screen, about the centre.
  view.viewProjection = glm::mat4(0.0f);
  view.viewProjection[0][0] = 1.0f / (2.0f * radius);
  view.viewProjection[2][1] = 1.0f / (2.0f * radius);
  view.viewProjection[3] =
      glm::vec4(-centre.x / (2.0f * radius), -centre.z / (2.0f * radius), 0, 1);
  view.viewportPixels = glm::vec2(200.0f);
  view.tolerancePixels = 0.25f;
  std::vector<glm::vec3> thin;
  render::appendContours(s.positions, s.normals, s.indices, view, thin);
  EXPECT_LT(thin.size(), full.size() / 2);
  EXPECT_GE(thin.size() / 2, 8u);
  // Every point of the full contour lies within the tolerance of the thinned one (200 px across
  // the view's 4 radii: 1 px = radius / 50).
  const float pixel = radius / 50.0f;
  for (const glm::vec3& p : full) {
    float nearest = 1e9f;
    for (std::size_t i = 0; i < thin.size(); i += 2) {
      const glm::vec2 a(thin[i].x, thin[i].z), b(thin[i + 1].x, thin[i + 1].z), q(p.x, p.z);
      const glm::vec2 d = b - a;
      const float t = std::clamp(glm::dot(q - a, d) / std::max(glm::dot(d, d), 1e-12f), 0.0f, 1.0f);
      nearest = std::min(nearest, glm::length(q - (a + t * d)));
    }
    EXPECT_LT(nearest, 0.26f * pixel);
  }
}

// A mesh seen from inside or wholly facing the camera has no contour.
TEST(Contours, NoneWhereTheSurfaceNeverTurnsAway) {
  const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<glm::vec3> normals(3, glm::vec3(0, 0, 1));
  const std::vector<std::uint32_t> indices = {0, 1, 2};
  render::ContourView view;
  view.eye = glm::vec3(0.2f, 0.2f, 2.0f);
  std::vector<glm::vec3> segments;
  render::appendContours(positions, normals, indices, view, segments);
  EXPECT_TRUE(segments.empty());
}

// Triangles turned away from the camera are left out before the GPU sees them: of a closed sphere,
// about half stay, every one that faces the eye among them, none of those clearly turned away.
TEST(FacingTriangles, AreTheHalfOfAClosedMeshThatFacesTheEye) {
  const glm::vec3 centre(0.0f, 1.0f, 0.0f);
  const Sphere s = sphere(centre, 0.1f, 24, 48);
  render::ContourView view;
  view.eye = glm::vec3(0.3f, 1.2f, 1.0f);
  std::vector<std::uint32_t> kept;
  render::appendFacingTriangles(s.positions, s.indices, view, 7, kept);
  ASSERT_EQ(kept.size() % 3, 0u);
  const std::size_t all = s.indices.size() / 3;
  EXPECT_GT(kept.size() / 3, all * 4 / 10);
  EXPECT_LT(kept.size() / 3, all * 6 / 10);
  std::size_t facing = 0;
  for (std::size_t t = 0; t < all; ++t) {
    const glm::vec3 a = s.positions[s.indices[3 * t]], b = s.positions[s.indices[3 * t + 1]],
                    c = s.positions[s.indices[3 * t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) < 1e-9f) continue;  // the poles' degenerate triangles
    const float cosine = glm::dot(glm::normalize(n), glm::normalize(view.eye - a));
    bool found = false;
    for (std::size_t k = 0; k + 2 < kept.size() && !found; k += 3) {
      found = kept[k] == s.indices[3 * t] + 7 && kept[k + 1] == s.indices[3 * t + 1] + 7 &&
              kept[k + 2] == s.indices[3 * t + 2] + 7;
    }
    if (cosine > 0.0f) {
      ++facing;
      EXPECT_TRUE(found) << "triangle " << t << " faces the eye but was left out";
    } else if (cosine < -0.01f) {
      EXPECT_FALSE(found) << "triangle " << t << " is turned away but was kept";
    }
  }
  EXPECT_GT(facing, 0u);
}

// Triangles in the plane z = 0 seen along -z through an orthographic 10 x 10 pixel grid (world
// units are pixels): those between pixel centres are left out, the others kept in order.
TEST(SampledTriangles, LeaveOutTrianglesBetweenPixelCentres) {
  render::ContourView view = orthographicAlong({0.0f, 0.0f, -1.0f});
  render::SampleGrid grid;
  // World (x, y) in [0, 10] onto the 10 x 10 viewport.
  grid.viewProjection = glm::mat4(1.0f);
  grid.viewProjection[0][0] = grid.viewProjection[1][1] = 0.2f;
  grid.viewProjection[3] = glm::vec4(-1.0f, -1.0f, 0.0f, 1.0f);
  grid.viewportPixels = glm::vec2(10.0f);
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
  auto add = [&](glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    const auto first = static_cast<std::uint32_t>(positions.size());
    for (glm::vec2 p : {a, b, c}) positions.emplace_back(p, 0.0f);
    indices.insert(indices.end(), {first, first + 1, first + 2});
  };
  add({2.6f, 2.6f}, {3.4f, 2.6f}, {2.6f, 3.4f});    // 0: inside one pixel, no centre: left out
  add({4.2f, 4.2f}, {4.8f, 4.2f}, {4.2f, 4.8f});    // 1: covers the centre (4.5, 4.5): kept
  add({6.0f, 6.0f}, {7.0f, 6.0f}, {6.0f, 7.0f});    // 2: the centre (6.5, 6.5) on its edge: kept
  add({6.0f, 1.0f}, {6.9f, 1.0f}, {6.0f, 1.9f});    // 3: box holds (6.5, 1.5), triangle not: out
  add({1.0f, 7.0f}, {9.0f, 7.2f}, {1.0f, 7.4f});    // 4: a long sliver between two rows: left out
  add({1.0f, 8.3f}, {9.0f, 8.5f}, {1.0f, 8.7f});    // 5: a long sliver over a row of centres: kept
  add({1.0f, 1.0f}, {1.0f, 5.0f}, {5.0f, 1.0f});    // 6: over many centres, turned away: out
  add({0.0f, 0.0f}, {10.0f, 0.0f}, {0.0f, 10.0f});  // 7: large: kept
  std::vector<glm::vec3> scratch;
  std::vector<std::uint32_t> kept;
  render::appendSampledTriangles(positions, indices, view, grid, 100, scratch, kept);
  const std::vector<std::uint32_t> expected = {103, 104, 105, 106, 107, 108,
                                               115, 116, 117, 121, 122, 123};
  EXPECT_EQ(kept, expected);
  // A triangle reaching behind the eye (perspective, w <= 0) is kept whatever its projection.
  positions.assign({{0.0f, 0.0f, 0.0f}, {0.1f, 0.0f, 0.0f}, {0.0f, 0.1f, 5.0f}});
  indices.assign({0, 1, 2});
  render::ContourView perspective;
  perspective.eye = glm::vec3(0.0f, 0.0f, 2.0f);
  grid.viewProjection = glm::perspective(glm::radians(40.0f), 1.0f, 0.1f, 10.0f) *
                        glm::lookAt(perspective.eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
  kept.clear();
  render::appendSampledTriangles(positions, indices, perspective, grid, 0, scratch, kept);
  EXPECT_EQ(kept.size(), 3u);
}

TEST(Contours, BoxEdgesAreTheTwelveAxisAlignedEdges) {
  const glm::vec3 lo(-1.0f, 0.0f, -2.0f), hi(1.0f, 2.5f, 1.0f);
  std::vector<glm::vec3> segments;
  render::appendBoxEdges(lo, hi, segments);
  ASSERT_EQ(segments.size(), 24u);
  int perAxis[3] = {0, 0, 0};
  for (std::size_t i = 0; i < segments.size(); i += 2) {
    const glm::vec3 d = glm::abs(segments[i + 1] - segments[i]);
    int axes = 0;
    for (int a = 0; a < 3; ++a) {
      if (d[a] > 0.0f) {
        ++axes;
        ++perAxis[a];
        EXPECT_FLOAT_EQ(d[a], hi[a] - lo[a]);
      }
    }
    EXPECT_EQ(axes, 1);
  }
  for (int a = 0; a < 3; ++a) EXPECT_EQ(perAxis[a], 4);
}

// The posed avatar's right hand seen from the front: its contour lies on the hand and runs along
// its outline (there and back along each finger).
TEST(AvatarContours, RunAlongThePosedRightHandsOutline) {
  plugin::BodyModel& model = generatedAvatar();
  render::PosedBody posed;
  ASSERT_TRUE(posed.pose(model, 0, Posture::neutral()).ok());
  const std::size_t hand = test::meshIndex(posed.level(), "rightHand");
  const auto& mesh = posed.meshes()[hand];
  const glm::vec3 centre = 0.5f * (mesh.minimum + mesh.maximum);
  render::ContourView view;
  view.eye = centre + glm::vec3(0.0f, 0.0f, 0.6f);
  std::vector<glm::vec3> segments;
  render::appendContours(mesh.positions, mesh.normals, posed.level().meshes[hand].indices, view,
                         segments);
  // Every point lies on the hand and the contour is long: at least the hand's outline twice
  // (there and back along each finger) in length.
  float length = 0.0f;
  for (std::size_t i = 0; i < segments.size(); i += 2) {
    for (int k = 0; k < 2; ++k) {
      const glm::vec3 p = segments[i + static_cast<std::size_t>(k)];
      EXPECT_TRUE(glm::all(glm::greaterThanEqual(p, mesh.minimum - 1e-4f)) &&
                  glm::all(glm::lessThanEqual(p, mesh.maximum + 1e-4f)));
    }
    length += glm::length(segments[i + 1] - segments[i]);
  }
  const glm::vec3 size = mesh.maximum - mesh.minimum;
  EXPECT_GT(length, 2.0f * (size.x + size.y));
}

// The contours are found from the posed normals: they must follow the posed surface (normals
// from the distance field differ from the triangles' own where primitives blend, so a few do
// not; a normal skinned the wrong way round would turn whole fingers).
TEST(PosedNormals, FollowThePosedSurface) {
  plugin::BodyModel& model = generatedAvatar();
  Posture posture = Posture::neutral();
  for (Dof dof : {Dof::rHand_index_mcpFE, Dof::rHand_middle_mcpFE, Dof::rHand_ring_pipFE,
                  Dof::rHand_wristFE}) {
    posture[dof] = 60.0f;
  }
  for (const Posture& p : {Posture::neutral(), posture}) {
    render::PosedBody posed;
    ASSERT_TRUE(posed.pose(model, 0, p).ok());
    for (std::size_t m = 0; m < posed.meshes().size(); ++m) {
      const auto& mesh = posed.meshes()[m];
      const auto deviation =
          normalDeviation(mesh.positions, mesh.normals, posed.level().meshes[m].indices);
      std::size_t far = 0;
      for (float d : deviation) far += d > 45.0f ? 1 : 0;
      std::vector<float> sorted = deviation;
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      EXPECT_LT(sorted[sorted.size() / 2], 10.0f) << posed.level().meshes[m].name;
      EXPECT_LT(far, deviation.size() / 20)
          << posed.level().meshes[m].name << ": " << far << " of " << deviation.size()
          << " vertices have normals more than 45 degrees off their surface";
    }
  }
}

}  // namespace
}  // namespace signwright
