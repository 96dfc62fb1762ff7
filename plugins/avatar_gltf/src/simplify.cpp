#include "simplify.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <queue>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace signwright::avatar {
namespace {

using plugin::LevelOfDetail;
using plugin::MorphTarget;
using plugin::SkinnedMesh;

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// How far a unit of difference in skin weights (half their L1 distance) or in colour (the largest
// channel) counts, metres: a vertex whose weights differ from its neighbour's by 0.1 costs as much
// as one a millimetre off the surface. Weights and colours change over a few edges on a skinned,
// painted mesh; collapsing across such a change moves a joint's crease or a lip's edge.
constexpr double kWeightScale = 0.01;
constexpr double kColourScale = 0.01;

// Squared distance from p to the triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
float squaredDistanceToTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                                const glm::vec3& c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  auto at = [&](const glm::vec3& q) { return glm::dot(p - q, p - q); };
  if (d1 <= 0.0f && d2 <= 0.0f) return at(a);
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0f && d4 <= d3) return at(b);
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return at(a + ab * (d1 / (d1 - d3)));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0f && d5 <= d6) return at(c);
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return at(a + ac * (d2 / (d2 - d6)));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f)
    return at(b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const float denominator = va + vb + vc;
  if (!(std::abs(denominator) > 0.0f)) return std::min({at(a), at(b), at(c)});
  const float v = vb / denominator, w = vc / denominator;
  return at(a + ab * v + ac * w);
}

// The triangles of a mesh in a uniform grid, for the nearest surface point of many queries.
class TriangleGrid {
 public:
  explicit TriangleGrid(const SkinnedMesh& mesh) : mesh_(mesh) {
    const std::size_t triangles = mesh.indices.size() / 3;
    lower_ = glm::vec3(std::numeric_limits<float>::max());
    glm::vec3 upper(std::numeric_limits<float>::lowest());
    for (std::uint32_t i : mesh.indices) {
      lower_ = glm::min(lower_, mesh.positions[i]);
      upper = glm::max(upper, mesh.positions[i]);
    }
    const glm::vec3 size = glm::max(upper - lower_, glm::vec3(1e-6f));
    // Cells half again as large as the mean edge (a few triangles each), but no more than about
    // two million of them.
    double edges = 0.0;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
      for (std::size_t k = 0; k < 3; ++k)
        edges += glm::length(mesh.positions[mesh.indices[i + k]] -
                             mesh.positions[mesh.indices[i + (k + 1) % 3]]);
    const float meanEdge =
        static_cast<float>(edges / std::max(3.0 * static_cast<double>(triangles), 1.0));
    cell_ = std::max({1.5f * meanEdge, std::cbrt(size.x * size.y * size.z / 2.0e6f), 1e-5f});
    for (int k = 0; k < 3; ++k) cells_[k] = static_cast<int>(size[k] / cell_) + 1;
    start_.assign(static_cast<std::size_t>(cells_[0] * cells_[1] * cells_[2]) + 1, 0);
    auto forEachCell = [&](std::size_t t, auto&& visit) {
      glm::vec3 lo = mesh.positions[mesh.indices[t * 3]], hi = lo;
      for (int k = 1; k < 3; ++k) {
        lo = glm::min(lo, mesh.positions[mesh.indices[t * 3 + static_cast<std::size_t>(k)]]);
        hi = glm::max(hi, mesh.positions[mesh.indices[t * 3 + static_cast<std::size_t>(k)]]);
      }
      const glm::ivec3 a = cellOf(lo), b = cellOf(hi);
      for (int z = a.z; z <= b.z; ++z)
        for (int y = a.y; y <= b.y; ++y)
          for (int x = a.x; x <= b.x; ++x) visit(flat({x, y, z}));
    };
    for (std::size_t t = 0; t < triangles; ++t)
      forEachCell(t, [&](std::size_t c) { ++start_[c + 1]; });
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    entries_.resize(start_.back());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t t = 0; t < triangles; ++t)
      forEachCell(t, [&](std::size_t c) { entries_[fill[c]++] = static_cast<std::uint32_t>(t); });
  }

  // The distance from p to the nearest triangle, or any distance of at most `enough` once one that
  // near is found (a search for the largest distance over many points needs no more).
  float distance(const glm::vec3& p, float enough) const {
    const float enoughSquared = enough * enough;
    const glm::ivec3 home = cellOf(p);
    // How far p lies outside the grid: rings nearer than that hold nothing closer.
    const glm::vec3 upper = lower_ + cell_ * glm::vec3(cells_[0], cells_[1], cells_[2]);
    const float outside = glm::length(glm::max(glm::max(lower_ - p, p - upper), glm::vec3(0.0f)));
    float best = std::numeric_limits<float>::max();
    const int rings = std::max({cells_[0], cells_[1], cells_[2]});
    for (int r = 0; r <= rings; ++r) {
      for (int z = home.z - r; z <= home.z + r; ++z) {
        if (z < 0 || z >= cells_[2]) continue;
        for (int y = home.y - r; y <= home.y + r; ++y) {
          if (y < 0 || y >= cells_[1]) continue;
          const bool face = std::abs(z - home.z) == r || std::abs(y - home.y) == r;
          for (int x = home.x - r; x <= home.x + r; x += (face ? 1 : std::max(2 * r, 1))) {
            if (x < 0 || x >= cells_[0]) continue;
            const std::size_t c = flat({x, y, z});
            for (std::uint32_t e = start_[c]; e < start_[c + 1]; ++e) {
              const std::size_t t = entries_[e];
              best = std::min(best,
                              squaredDistanceToTriangle(p, mesh_.positions[mesh_.indices[t * 3]],
                                                        mesh_.positions[mesh_.indices[t * 3 + 1]],
                                                        mesh_.positions[mesh_.indices[t * 3 + 2]]));
            }
            if (best <= enoughSquared) return std::sqrt(best);
          }
        }
      }
      // Every cell not yet searched lies outside the box of rings 0 to r: at least as far from p
      // as that box's nearest face (and no nearer than the grid).
      float reach = std::numeric_limits<float>::max();
      for (int k = 0; k < 3; ++k) {
        const float low = lower_[k] + static_cast<float>(home[k] - r) * cell_;
        const float high = lower_[k] + static_cast<float>(home[k] + r + 1) * cell_;
        if (home[k] - r > 0) reach = std::min(reach, p[k] - low);
        if (home[k] + r + 1 < cells_[k]) reach = std::min(reach, high - p[k]);
      }
      reach = std::max(reach, outside);
      if (best < std::numeric_limits<float>::max() && std::sqrt(best) <= reach) break;
    }
    return std::sqrt(best);
  }

 private:
  glm::ivec3 cellOf(const glm::vec3& p) const {
    glm::ivec3 c;
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<int>(std::floor((p[k] - lower_[k]) / cell_)), 0, cells_[k] - 1);
    return c;
  }
  std::size_t flat(const glm::ivec3& c) const {
    return static_cast<std::size_t>((c.z * cells_[1] + c.y) * cells_[0] + c.x);
  }

  const SkinnedMesh& mesh_;
  glm::vec3 lower_{0.0f};
  float cell_ = 1.0f;
  std::array<int, 3> cells_{1, 1, 1};
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> entries_;
};

// The largest distance to the surface of `to` from the vertices of `from`, and, where `from` is
// the coarse mesh (whose large triangles may bulge away between their vertices, which lie on the
// fine surface), from its triangle centres and edge midpoints instead.
float oneSidedDistance(const SkinnedMesh& from, const TriangleGrid& to, bool coarse) {
  float largest = 0.0f;
  if (!coarse) {
    for (const glm::vec3& p : from.positions) largest = std::max(largest, to.distance(p, largest));
    return largest;
  }
  for (std::size_t t = 0; t + 2 < from.indices.size(); t += 3) {
    const glm::vec3 a = from.positions[from.indices[t]], b = from.positions[from.indices[t + 1]],
                    c = from.positions[from.indices[t + 2]];
    for (const glm::vec3& p : {(a + b + c) / 3.0f, 0.5f * (a + b), 0.5f * (b + c), 0.5f * (c + a)})
      largest = std::max(largest, to.distance(p, largest));
  }
  return largest;
}

// A symmetric 4x4 quadric (the sum of squared distances to planes, weighted by area).
struct Quadric {
  std::array<double, 10> q{};  // a2 ab ac ad b2 bc bd c2 cd d2
  double area = 0.0;

  static Quadric plane(const glm::dvec3& n, double d, double weight) {
    Quadric m;
    m.q = {n.x * n.x, n.x * n.y, n.x * n.z, n.x * d, n.y * n.y,
           n.y * n.z, n.y * d,   n.z * n.z, n.z * d, d * d};
    for (double& v : m.q) v *= weight;
    m.area = weight;
    return m;
  }
  Quadric& operator+=(const Quadric& o) {
    for (std::size_t i = 0; i < q.size(); ++i) q[i] += o.q[i];
    area += o.area;
    return *this;
  }
  double error(const glm::dvec3& p) const {
    const double x = p.x, y = p.y, z = p.z;
    return q[0] * x * x + 2 * q[1] * x * y + 2 * q[2] * x * z + 2 * q[3] * x + q[4] * y * y +
           2 * q[5] * y * z + 2 * q[6] * y + q[7] * z * z + 2 * q[8] * z + q[9];
  }
};

struct Candidate {
  float cost;
  std::uint32_t from, to;  // position ids
  std::uint32_t stampFrom, stampTo;
  bool operator>(const Candidate& o) const { return cost > o.cost; }
};

// One mesh and its morph targets, simplified step by step with a snapshot at each tolerance.
class Simplifier {
 public:
  Simplifier(const SkinnedMesh& mesh, std::vector<const MorphTarget*> targets)
      : mesh_(mesh), targets_(std::move(targets)) {
    const std::size_t n = mesh.positions.size();
    // One id per distinct position: vertices that share one (a seam) are wedges of it.
    positionOf_.resize(n);
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> byHash;
    for (std::uint32_t v = 0; v < n; ++v) {
      std::array<std::uint32_t, 3> bits;
      std::memcpy(bits.data(), &mesh.positions[v], sizeof bits);
      const std::uint64_t hash = (static_cast<std::uint64_t>(bits[0]) * 0x9E3779B97F4A7C15ull) ^
                                 (static_cast<std::uint64_t>(bits[1]) * 0xC2B2AE3D27D4EB4Full) ^
                                 (bits[2] * 0x165667B1ull);
      std::vector<std::uint32_t>& same = byHash[hash];
      std::uint32_t id = kNone;
      for (std::uint32_t other : same) {
        if (mesh.positions[other] == mesh.positions[v]) id = positionOf_[other];
      }
      if (id == kNone) {
        id = static_cast<std::uint32_t>(point_.size());
        point_.push_back(mesh.positions[v]);
        same.push_back(v);
      }
      positionOf_[v] = id;
    }
    const std::size_t ids = point_.size();
    wedges_.assign(ids, 0);
    for (std::uint32_t v = 0; v < n; ++v) ++wedges_[positionOf_[v]];
    firstVertex_.assign(ids, kNone);
    for (std::uint32_t v = 0; v < n; ++v)
      if (firstVertex_[positionOf_[v]] == kNone) firstVertex_[positionOf_[v]] = v;

    // Triangles, without those degenerate in position.
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const std::array<std::uint32_t, 3> tri{mesh.indices[t], mesh.indices[t + 1],
                                             mesh.indices[t + 2]};
      const std::uint32_t a = positionOf_[tri[0]], b = positionOf_[tri[1]], c = positionOf_[tri[2]];
      if (a == b || b == c || c == a) continue;
      triangles_.push_back(tri);
    }
    alive_.assign(triangles_.size(), true);
    trianglesOf_.resize(ids);
    quadric_.resize(ids);
    for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
      const glm::dvec3 a = point(t, 0), b = point(t, 1), c = point(t, 2);
      const glm::dvec3 cross = glm::cross(b - a, c - a);
      const double twiceArea = glm::length(cross);
      Quadric plane;
      if (twiceArea > 0.0) {
        const glm::dvec3 normal = cross / twiceArea;
        plane = Quadric::plane(normal, -glm::dot(normal, a), 0.5 * twiceArea);
      }
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t id = positionOf_[triangles_[t][static_cast<std::size_t>(k)]];
        trianglesOf_[id].push_back(t);
        quadric_[id] += plane;
      }
    }
    // Locked: seams, borders and non-manifold edges (an edge of other than two triangles).
    locked_.assign(ids, false);
    for (std::uint32_t id = 0; id < ids; ++id)
      if (wedges_[id] > 1) locked_[id] = true;
    std::unordered_map<std::uint64_t, int> edgeUses;
    auto key = [](std::uint32_t a, std::uint32_t b) {
      return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
    };
    for (const auto& tri : triangles_)
      for (int k = 0; k < 3; ++k)
        ++edgeUses[key(positionOf_[tri[static_cast<std::size_t>(k)]],
                       positionOf_[tri[static_cast<std::size_t>((k + 1) % 3)]])];
    for (const auto& [edge, uses] : edgeUses) {
      if (uses == 2) continue;
      locked_[static_cast<std::uint32_t>(edge >> 32)] = true;
      locked_[static_cast<std::uint32_t>(edge & 0xffffffffu)] = true;
    }
    // Each position's morph deltas, dense per target.
    deltas_.assign(targets_.size(), {});
    for (std::size_t m = 0; m < targets_.size(); ++m) {
      deltas_[m].assign(n, glm::vec3(0.0f));
      const MorphTarget& target = *targets_[m];
      for (std::size_t k = 0; k < target.vertices.size() && k < target.positionDeltas.size(); ++k)
        if (target.vertices[k] < n) deltas_[m][target.vertices[k]] = target.positionDeltas[k];
    }
    stamp_.assign(ids, 0);
    removed_.assign(ids, false);
    for (std::uint32_t id = 0; id < ids; ++id) push(id);
  }

  // Collapses while the cheapest collapse costs at most `tolerance` (metres), then returns the
  // mesh as it stands with its morph targets (mesh index `meshIndex`).
  std::pair<SkinnedMesh, std::vector<MorphTarget>> simplifyTo(float tolerance,
                                                              std::size_t meshIndex) {
    const float limit = tolerance * tolerance;
    while (!queue_.empty() && queue_.top().cost <= limit) {
      const Candidate c = queue_.top();
      queue_.pop();
      if (removed_[c.from] || removed_[c.to] || stamp_[c.from] != c.stampFrom ||
          stamp_[c.to] != c.stampTo)
        continue;
      collapse(c.from, c.to);
    }
    return snapshot(meshIndex);
  }

 private:
  glm::dvec3 point(std::uint32_t t, int k) const {
    return glm::dvec3(point_[positionOf_[triangles_[t][static_cast<std::size_t>(k)]]]);
  }

  // The neighbours of a position over its live triangles.
  void neighbours(std::uint32_t id, std::vector<std::uint32_t>& out) const {
    out.clear();
    for (std::uint32_t t : trianglesOf_[id]) {
      if (!alive_[t]) continue;
      for (std::uint32_t v : triangles_[t]) {
        const std::uint32_t other = positionOf_[v];
        if (other != id && std::find(out.begin(), out.end(), other) == out.end())
          out.push_back(other);
      }
    }
  }

  // What smearing `from`'s vertex into `to`'s costs besides the geometry, squared metres.
  double attributeCost(std::uint32_t from, std::uint32_t to) const {
    const std::uint32_t a = firstVertex_[from], b = firstVertex_[to];
    double cost = 0.0;
    if (a < mesh_.weights.size() && b < mesh_.weights.size()) {
      // The same joints may sit in other slots: compare weight per joint.
      double difference = 0.0;
      for (std::size_t i = 0; i < plugin::kMaxJointInfluences; ++i) {
        float other = 0.0f, otherOfB = 0.0f;
        for (std::size_t j = 0; j < plugin::kMaxJointInfluences; ++j) {
          if (mesh_.joints[b][j] == mesh_.joints[a][i])
            other += mesh_.weights[b][static_cast<int>(j)];
          if (mesh_.joints[a][j] == mesh_.joints[b][i])
            otherOfB += mesh_.weights[a][static_cast<int>(j)];
        }
        difference += std::abs(mesh_.weights[a][static_cast<int>(i)] - other);
        if (otherOfB == 0.0f) difference += mesh_.weights[b][static_cast<int>(i)];
      }
      const double w = 0.5 * difference * kWeightScale;
      cost += w * w;
    }
    if (a < mesh_.colours.size() && b < mesh_.colours.size()) {
      const glm::vec4 d = glm::abs(mesh_.colours[a] - mesh_.colours[b]);
      const double c = std::max({d.x, d.y, d.z, d.w}) * kColourScale;
      cost += c * c;
    }
    // The largest change of any morph target's offset, as the surface would move when it is on.
    double morph = 0.0;
    for (const std::vector<glm::vec3>& deltas : deltas_) {
      const glm::vec3 d = deltas[a] - deltas[b];
      morph = std::max(morph, static_cast<double>(glm::dot(d, d)));
    }
    return cost + morph;
  }

  double cost(std::uint32_t from, std::uint32_t to) const {
    Quadric q = quadric_[from];
    q += quadric_[to];
    const double geometric =
        q.area > 0.0 ? std::max(q.error(glm::dvec3(point_[to])), 0.0) / q.area : 0.0;
    return geometric + attributeCost(from, to);
  }

  // Candidates from `id` to each neighbour, and from each movable neighbour to `id`.
  void push(std::uint32_t id) {
    neighbours(id, scratch_);
    for (std::uint32_t other : scratch_) {
      if (!locked_[id])
        queue_.push({static_cast<float>(cost(id, other)), id, other, stamp_[id], stamp_[other]});
      if (!locked_[other])
        queue_.push({static_cast<float>(cost(other, id)), other, id, stamp_[other], stamp_[id]});
    }
  }

  // Moves position `from` (one vertex, not locked) onto `to`, unless that would fold or flip a
  // triangle or join two sheets (the link condition).
  void collapse(std::uint32_t from, std::uint32_t to) {
    std::vector<std::uint32_t> fromRing, toRing;
    neighbours(from, fromRing);
    neighbours(to, toRing);
    std::uint32_t toVertex = kNone;
    int shared = 0;
    for (std::uint32_t t : trianglesOf_[from]) {
      if (!alive_[t]) continue;
      bool hasTo = false;
      for (std::uint32_t v : triangles_[t])
        if (positionOf_[v] == to) {
          hasTo = true;
          toVertex = v;
        }
      if (hasTo) ++shared;
    }
    if (toVertex == kNone || shared != 2) return;
    int common = 0;
    for (std::uint32_t p : fromRing)
      if (std::find(toRing.begin(), toRing.end(), p) != toRing.end()) ++common;
    if (common != 2) return;
    const glm::vec3 target = point_[to];
    for (std::uint32_t t : trianglesOf_[from]) {
      if (!alive_[t]) continue;
      std::array<glm::vec3, 3> p;
      bool hasTo = false;
      for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t id = positionOf_[triangles_[t][k]];
        hasTo = hasTo || id == to;
        p[k] = point_[id];
      }
      if (hasTo) continue;
      const glm::vec3 before = glm::cross(p[1] - p[0], p[2] - p[0]);
      for (std::size_t k = 0; k < 3; ++k)
        if (positionOf_[triangles_[t][k]] == from) p[k] = target;
      const glm::vec3 after = glm::cross(p[1] - p[0], p[2] - p[0]);
      const float lengths = glm::length(before) * glm::length(after);
      if (!(lengths > 0.0f) || glm::dot(before, after) < 0.25f * lengths) return;
    }
    for (std::uint32_t t : trianglesOf_[from]) {
      if (!alive_[t]) continue;
      bool hasTo = false;
      for (std::uint32_t v : triangles_[t]) hasTo = hasTo || positionOf_[v] == to;
      if (hasTo) {
        alive_[t] = false;
        continue;
      }
      for (std::uint32_t& v : triangles_[t])
        if (positionOf_[v] == from) v = toVertex;
      trianglesOf_[to].push_back(t);
    }
    trianglesOf_[from].clear();
    removed_[from] = true;
    quadric_[to] += quadric_[from];
    ++stamp_[to];
    auto& list = trianglesOf_[to];
    list.erase(
        std::remove_if(list.begin(), list.end(), [&](std::uint32_t t) { return !alive_[t]; }),
        list.end());
    push(to);
  }

  std::pair<SkinnedMesh, std::vector<MorphTarget>> snapshot(std::size_t meshIndex) const {
    SkinnedMesh out;
    out.name = mesh_.name;
    out.material = mesh_.material;
    std::vector<std::uint32_t> newIndex(mesh_.positions.size(), kNone);
    for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
      if (!alive_[t]) continue;
      for (std::uint32_t v : triangles_[t]) {
        if (newIndex[v] == kNone) {
          newIndex[v] = static_cast<std::uint32_t>(out.positions.size());
          out.positions.push_back(mesh_.positions[v]);
          out.normals.push_back(mesh_.normals[v]);
          if (!mesh_.uvs.empty()) out.uvs.push_back(mesh_.uvs[v]);
          if (!mesh_.colours.empty()) out.colours.push_back(mesh_.colours[v]);
          out.joints.push_back(mesh_.joints[v]);
          out.weights.push_back(mesh_.weights[v]);
        }
        out.indices.push_back(newIndex[v]);
      }
    }
    std::vector<MorphTarget> targets;
    for (const MorphTarget* target : targets_) {
      MorphTarget kept;
      kept.name = target->name;
      kept.mesh = meshIndex;
      const bool normals = target->normalDeltas.size() == target->vertices.size();
      for (std::size_t k = 0; k < target->vertices.size(); ++k) {
        const std::uint32_t v = target->vertices[k];
        if (v >= newIndex.size() || newIndex[v] == kNone) continue;
        kept.vertices.push_back(newIndex[v]);
        kept.positionDeltas.push_back(target->positionDeltas[k]);
        if (normals) kept.normalDeltas.push_back(target->normalDeltas[k]);
      }
      targets.push_back(std::move(kept));
    }
    return {std::move(out), std::move(targets)};
  }

  const SkinnedMesh& mesh_;
  std::vector<const MorphTarget*> targets_;
  std::vector<std::uint32_t> positionOf_;                // vertex -> position id
  std::vector<glm::vec3> point_;                         // position id -> position
  std::vector<std::uint32_t> wedges_;                    // vertices per position id
  std::vector<std::uint32_t> firstVertex_;               // a vertex of each position id
  std::vector<std::array<std::uint32_t, 3>> triangles_;  // vertex indices
  std::vector<bool> alive_;
  std::vector<std::vector<std::uint32_t>> trianglesOf_;  // position id -> triangles
  std::vector<Quadric> quadric_;
  std::vector<bool> locked_;
  std::vector<bool> removed_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::vector<glm::vec3>> deltas_;  // [target][vertex]
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue_;
  std::vector<std::uint32_t> scratch_;
};

}  // namespace

std::vector<LevelOfDetail> simplifiedLevels(const LevelOfDetail& fine,
                                            std::span<const float> tolerances) {
  std::vector<LevelOfDetail> levels(tolerances.size());
  for (LevelOfDetail& level : levels) {
    level.meshes.resize(fine.meshes.size());
    level.morphTargets.resize(fine.morphTargets.size());
  }
  for (std::size_t m = 0; m < fine.meshes.size(); ++m) {
    const SkinnedMesh& mesh = fine.meshes[m];
    std::vector<const MorphTarget*> targets;
    std::vector<std::size_t> slots;  // each target's index among the fine level's
    for (std::size_t t = 0; t < fine.morphTargets.size(); ++t) {
      if (fine.morphTargets[t].mesh != m) continue;
      targets.push_back(&fine.morphTargets[t]);
      slots.push_back(t);
    }
    Simplifier simplifier(mesh, targets);
    const TriangleGrid fineGrid(mesh);
    for (std::size_t l = 0; l < tolerances.size(); ++l) {
      auto [coarse, coarseTargets] = simplifier.simplifyTo(tolerances[l], m);
      if (l > 0 && coarse.indices.size() == levels[l - 1].meshes[m].indices.size()) {
        coarse.deviation = levels[l - 1].meshes[m].deviation;  // nothing collapsed since
      } else if (coarse.indices.size() < mesh.indices.size()) {
        const TriangleGrid coarseGrid(coarse);
        coarse.deviation = std::max(oneSidedDistance(coarse, fineGrid, true),
                                    oneSidedDistance(mesh, coarseGrid, false));
      }
      levels[l].meshes[m] = std::move(coarse);
      for (std::size_t k = 0; k < slots.size(); ++k)
        levels[l].morphTargets[slots[k]] = std::move(coarseTargets[k]);
    }
  }
  return levels;
}

}  // namespace signwright::avatar
