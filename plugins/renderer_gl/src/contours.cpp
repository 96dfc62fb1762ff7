#include "signwright/renderer_gl/contours.hpp"

#include <algorithm>
#include <utility>

#include <glm/geometric.hpp>

namespace signwright::render {
namespace {

// Scratch space per thread, so that tracing allocates nothing after the first calls.
struct Scratch {
  std::vector<float> g;
  std::vector<std::uint8_t> visited;
  std::vector<glm::vec3> forward, backward, chain;
  std::vector<glm::vec2> screen;
  std::vector<std::uint8_t> keep;
  std::vector<std::uint8_t> behind;  // no place on screen (behind the camera): always kept
  std::vector<std::pair<std::size_t, std::size_t>> stack;
};
Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// Thins `chain` to the points a Douglas-Peucker pass keeps within `tolerance` pixels on screen
// and appends the segments between them.
void appendThinned(const std::vector<glm::vec3>& chain, const ContourView& view, Scratch& s,
                   std::vector<glm::vec3>& segments) {
  const std::size_t n = chain.size();
  if (n < 2) return;
  s.keep.assign(n, 0);
  s.keep.front() = s.keep.back() = 1;
  if (view.tolerancePixels > 0.0f && n > 2) {
    s.screen.resize(n);
    s.behind.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const glm::vec4 clip = view.viewProjection * glm::vec4(chain[i], 1.0f);
      if (clip.w <= 1e-6f) {
        s.keep[i] = 1;
        s.behind[i] = 1;
        s.screen[i] = glm::vec2(0.0f);
        continue;
      }
      s.screen[i] = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * view.viewportPixels;
    }
    const float tolerance2 = view.tolerancePixels * view.tolerancePixels;
    s.stack.clear();
    s.stack.emplace_back(0, n - 1);
    while (!s.stack.empty()) {
      const auto [first, last] = s.stack.back();
      s.stack.pop_back();
      if (last <= first + 1) continue;
      const glm::vec2 a = s.screen[first], d = s.screen[last] - a;
      const float length2 = glm::dot(d, d);
      float worst = -1.0f;
      std::size_t at = first;
      for (std::size_t i = first + 1; i < last; ++i) {
        const glm::vec2 v = s.screen[i] - a;
        float distance2;
        if (length2 > 1e-12f) {
          const float t = std::clamp(glm::dot(v, d) / length2, 0.0f, 1.0f);
          const glm::vec2 off = v - t * d;
          distance2 = glm::dot(off, off);
        } else {
          distance2 = glm::dot(v, v);
        }
        if (s.behind[i]) distance2 = 1e30f;
        if (distance2 > worst) {
          worst = distance2;
          at = i;
        }
      }
      if (worst > tolerance2) {
        s.keep[at] = 1;
        s.stack.emplace_back(first, at);
        s.stack.emplace_back(at, last);
      }
    }
  } else {
    std::fill(s.keep.begin(), s.keep.end(), 1);
  }
  std::size_t previous = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (!s.keep[i]) continue;
    segments.push_back(chain[previous]);
    segments.push_back(chain[i]);
    previous = i;
  }
}

}  // namespace

ContourMesh::ContourMesh(std::span<const std::uint32_t> indices)
    : indices_(indices.begin(), indices.end()) {
  const std::size_t triangles = indices_.size() / 3;
  indices_.resize(triangles * 3);
  neighbours_.assign(triangles * 3, -1);
  // Each edge as (smaller vertex, larger vertex, triangle * 3 + k), sorted so that the two sides of
  // an edge are next to each other. An edge with more than two triangles joins none of them.
  struct Side {
    std::uint64_t key;
    std::uint32_t slot;
  };
  std::vector<Side> sides;
  sides.reserve(indices_.size());
  for (std::size_t t = 0; t < triangles; ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t a = indices_[3 * t + k], b = indices_[3 * t + (k + 1) % 3];
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      sides.push_back({key, static_cast<std::uint32_t>(3 * t + k)});
    }
  }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) { return x.key < y.key; });
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    if (j - i == 2) {
      neighbours_[sides[i].slot] = static_cast<std::int32_t>(sides[i + 1].slot / 3);
      neighbours_[sides[i + 1].slot] = static_cast<std::int32_t>(sides[i].slot / 3);
    }
    i = j;
  }
}

void ContourMesh::appendContours(std::span<const glm::vec3> positions,
                                 std::span<const glm::vec3> normals, const ContourView& view,
                                 std::vector<glm::vec3>& segments) const {
  Scratch& s = scratch();
  // g per vertex: positive where the surface faces the eye (g == 0 counts as facing it, so that a
  // zero corner is not a crossing on both its edges).
  s.g.resize(positions.size());
  if (view.orthographic) {
    for (std::size_t v = 0; v < positions.size(); ++v) s.g[v] = -glm::dot(normals[v], view.forward);
  } else {
    for (std::size_t v = 0; v < positions.size(); ++v) {
      s.g[v] = glm::dot(normals[v], view.eye - positions[v]);
    }
  }
  const std::vector<float>& g = s.g;
  const std::size_t triangles = triangleCount();
  auto crosses = [&](std::size_t t, std::size_t k) {
    const std::uint32_t a = indices_[3 * t + k], b = indices_[3 * t + (k + 1) % 3];
    return (g[a] >= 0.0f) != (g[b] >= 0.0f);
  };
  // The zero of g on edge k of t, computed from the edge's smaller vertex, so that both triangles
  // of an edge give the same point.
  auto zeroOn = [&](std::size_t t, std::size_t k) {
    std::uint32_t a = indices_[3 * t + k], b = indices_[3 * t + (k + 1) % 3];
    if (b < a) std::swap(a, b);
    const float u = g[a] / (g[a] - g[b]);
    return positions[a] + u * (positions[b] - positions[a]);
  };
  // The crossing edge of t other than `other` (3: the first).
  auto otherCrossing = [&](std::size_t t, std::size_t other) {
    for (std::size_t k = 0; k < 3; ++k) {
      if (k != other && crosses(t, k)) return k;
    }
    return std::size_t{3};
  };
  // The edge of triangle n shared with edge k of t.
  auto sharedEdge = [&](std::size_t n, std::size_t t, std::size_t k) {
    const std::uint32_t a = indices_[3 * t + k], b = indices_[3 * t + (k + 1) % 3];
    for (std::size_t j = 0; j < 3; ++j) {
      const std::uint32_t c = indices_[3 * n + j], d = indices_[3 * n + (j + 1) % 3];
      if ((c == a && d == b) || (c == b && d == a)) return j;
    }
    return std::size_t{3};
  };
  // Walks from t out through edge k, appending each next crossing point, until the chain ends at
  // an open edge, a triangle already walked, or `start` (a closed loop). Returns whether closed.
  auto walk = [&](std::size_t start, std::size_t t, std::size_t k, std::vector<glm::vec3>& out) {
    for (;;) {
      const std::int32_t next = neighbours_[3 * t + k];
      if (next < 0) return false;
      const auto n = static_cast<std::size_t>(next);
      if (n == start) return true;
      if (s.visited[n]) return false;
      const std::size_t entry = sharedEdge(n, t, k);
      const std::size_t exit = entry < 3 ? otherCrossing(n, entry) : 3;
      if (exit == 3) return false;
      s.visited[n] = 1;
      out.push_back(zeroOn(n, exit));
      t = n;
      k = exit;
    }
  };

  s.visited.assign(triangles, 0);
  for (std::size_t t = 0; t < triangles; ++t) {
    // Most triangles lie wholly on one side.
    const bool facing = g[indices_[3 * t]] >= 0.0f;
    if (facing == (g[indices_[3 * t + 1]] >= 0.0f) && facing == (g[indices_[3 * t + 2]] >= 0.0f))
      continue;
    if (s.visited[t]) continue;
    const std::size_t first = otherCrossing(t, 3);
    if (first == 3) continue;
    const std::size_t second = otherCrossing(t, first);
    if (second == 3) continue;
    s.visited[t] = 1;
    s.forward.clear();
    s.backward.clear();
    s.forward.push_back(zeroOn(t, second));
    const bool closed = walk(t, t, second, s.forward);
    if (!closed) walk(t, t, first, s.backward);
    // The chain: the backward part reversed, the start point, the forward part (a closed loop
    // ends where it began).
    s.chain.assign(s.backward.rbegin(), s.backward.rend());
    s.chain.push_back(zeroOn(t, first));
    s.chain.insert(s.chain.end(), s.forward.begin(), s.forward.end());
    if (closed) s.chain.push_back(s.chain.front());
    appendThinned(s.chain, view, s, segments);
  }
}

void appendContours(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                    std::span<const std::uint32_t> indices, const ContourView& view,
                    std::vector<glm::vec3>& segments) {
  ContourMesh(indices).appendContours(positions, normals, view, segments);
}

namespace {

// Whether a triangle faces away from the eye by more than 0.1 % of |n| |toEye| (a triangle seen
// within about 0.06 degrees of edge-on stays, for the GPU to decide).
bool turnedAway(glm::vec3 a, glm::vec3 b, glm::vec3 c, const ContourView& view) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  const glm::vec3 toEye = view.orthographic ? -view.forward : view.eye - a;
  const float facing = glm::dot(n, toEye);
  return facing < 0.0f && facing * facing > 1e-6f * glm::dot(n, n) * glm::dot(toEye, toEye);
}

// The pixel-grid margin: a sample this close outside a triangle counts as inside.
constexpr float kSampleMargin = 1.0f / 64.0f;
// Triangles whose box holds more pixel centres than this are kept without testing them one by one.
constexpr int kMostSamplesTested = 6;

// floor and ceil without a library call (the baseline x86-64 instruction set has no rounding
// instruction); exact for the window coordinates met here.
int floorToInt(float x) {
  const int i = static_cast<int>(x);
  return i - (static_cast<float>(i) > x ? 1 : 0);
}
int ceilToInt(float x) {
  const int i = static_cast<int>(x);
  return i + (static_cast<float>(i) < x ? 1 : 0);
}

// Whether the window-space triangle (x, y; z unused; counter-clockwise is front) may draw a
// pixel of a single-sampled framebuffer that culls back faces: it is not clearly turned away and
// a pixel centre lies in it, each within the margin.
bool mayDrawSample(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  const float minX = std::min(a.x, std::min(b.x, c.x)), maxX = std::max(a.x, std::max(b.x, c.x));
  const float minY = std::min(a.y, std::min(b.y, c.y)), maxY = std::max(a.y, std::max(b.y, c.y));
  // Turned away: the signed area is negative by more than moving each corner by the margin could
  // change it.
  const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (area < -4.0f * kSampleMargin * (maxX - minX + maxY - minY)) return false;
  // Centres at k + 0.5: the columns firstX..lastX and rows firstY..lastY lie in the box.
  const int firstX = ceilToInt(minX - kSampleMargin - 0.5f);
  const int lastX = floorToInt(maxX + kSampleMargin - 0.5f);
  const int firstY = ceilToInt(minY - kSampleMargin - 0.5f);
  const int lastY = floorToInt(maxY + kSampleMargin - 0.5f);
  if (firstX > lastX || firstY > lastY) return false;
  if ((lastX - firstX + 1) * (lastY - firstY + 1) > kMostSamplesTested) return true;
  if (area == 0.0f) return false;
  // Edge functions, signed by the triangle's winding; a centre outside an edge by at most the
  // margin (edge function >= -margin x edge length) counts as inside.
  const float sign = area > 0.0f ? 1.0f : -1.0f;
  const glm::vec2 from[3] = {a, b, c};
  const glm::vec2 along[3] = {b - a, c - b, a - c};
  float slack[3];  // (margin x edge length) squared
  for (int e = 0; e < 3; ++e) {
    slack[e] = kSampleMargin * kSampleMargin * glm::dot(along[e], along[e]);
  }
  for (int y = firstY; y <= lastY; ++y) {
    for (int x = firstX; x <= lastX; ++x) {
      const glm::vec2 p(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      bool inside = true;
      for (int e = 0; e < 3 && inside; ++e) {
        const glm::vec2 d = p - from[e];
        const float edge = sign * (along[e].x * d.y - along[e].y * d.x);
        inside = edge >= 0.0f || edge * edge <= slack[e];
      }
      if (inside) return true;
    }
  }
  return false;
}

}  // namespace

void appendFacingTriangles(std::span<const glm::vec3> positions,
                           std::span<const std::uint32_t> indices, const ContourView& view,
                           std::uint32_t base, std::vector<std::uint32_t>& out) {
  const std::size_t triangles = indices.size() / 3;
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint32_t i0 = indices[3 * t], i1 = indices[3 * t + 1], i2 = indices[3 * t + 2];
    if (turnedAway(positions[i0], positions[i1], positions[i2], view)) continue;
    out.push_back(base + i0);
    out.push_back(base + i1);
    out.push_back(base + i2);
  }
}

void appendSampledTriangles(std::span<const glm::vec3> positions,
                            std::span<const std::uint32_t> indices, const ContourView& view,
                            const SampleGrid& grid, std::uint32_t base,
                            std::vector<glm::vec3>& scratch, std::vector<std::uint32_t>& out) {
  // Window coordinates of every vertex; z < 0 marks one at or behind the eye's plane.
  scratch.resize(positions.size());
  const glm::vec2 half = 0.5f * grid.viewportPixels;
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const glm::vec4 clip = grid.viewProjection * glm::vec4(positions[v], 1.0f);
    if (clip.w <= 1e-6f) {
      scratch[v] = glm::vec3(0.0f, 0.0f, -1.0f);
      continue;
    }
    const float inverse = 1.0f / clip.w;
    scratch[v] =
        glm::vec3((clip.x * inverse + 1.0f) * half.x, (clip.y * inverse + 1.0f) * half.y, 1.0f);
  }
  const std::size_t triangles = indices.size() / 3;
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint32_t i0 = indices[3 * t], i1 = indices[3 * t + 1], i2 = indices[3 * t + 2];
    const glm::vec3 &a = scratch[i0], &b = scratch[i1], &c = scratch[i2];
    // In front of the eye, the window-space winding says whether it faces the camera (as the
    // GPU's culling decides); reaching behind the eye, the eye-space test.
    if (a.z < 0.0f || b.z < 0.0f || c.z < 0.0f) {
      if (turnedAway(positions[i0], positions[i1], positions[i2], view)) continue;
    } else if (!mayDrawSample(a, b, c)) {
      continue;
    }
    out.push_back(base + i0);
    out.push_back(base + i1);
    out.push_back(base + i2);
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
