#include "surface_nets.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

namespace signwright::avatar {
namespace {

constexpr int kBlockPoints = 8;   // grid points per block edge
constexpr float kOutside = 1.0f;  // stands for "far outside" in skipped blocks, metres
// How much faster than 1 m/m the field may change. The ellipsoid estimate and scaled cones are
// not exact distances; a generous bound only costs evaluating a few more blocks.
constexpr float kLipschitz = 1.6f;

int ceilDiv(int a, int b) {
  return (a + b - 1) / b;
}

struct Grid {
  int n[3] = {0, 0, 0};
  glm::vec3 origin{0.0f};
  float h = 0.0f;
  std::size_t at(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n[1]) +
            static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(n[0]) +
           static_cast<std::size_t>(i);
  }
  glm::vec3 point(int i, int j, int k) const {
    return origin +
           glm::vec3(static_cast<float>(i), static_cast<float>(j), static_cast<float>(k)) * h;
  }
};

bool hasSolid(std::span<const Primitive> primitives, std::span<const std::uint16_t> list) {
  for (std::uint16_t index : list) {
    if (primitives[index].operation == Operation::Union) return true;
  }
  return false;
}

// Keeps the triangles of components with at least `keepFraction` of the largest component's
// triangles, and the vertices they use.
void dropSmallComponents(SurfaceMesh& mesh, float keepFraction) {
  const std::size_t vertexCount = mesh.positions.size();
  std::vector<std::uint32_t> parent(vertexCount);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t v) {
    while (parent[v] != v) {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return v;
  };
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = find(mesh.indices[t]);
    const std::uint32_t b = find(mesh.indices[t + 1]);
    const std::uint32_t c = find(mesh.indices[t + 2]);
    parent[b] = a;
    parent[find(c)] = a;
  }
  std::vector<std::uint32_t> triangles(vertexCount, 0);
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) ++triangles[find(mesh.indices[t])];
  const std::uint32_t largest = *std::max_element(triangles.begin(), triangles.end());
  const auto threshold = static_cast<std::uint32_t>(keepFraction * static_cast<float>(largest));

  std::vector<std::uint32_t> remap(vertexCount, UINT32_MAX);
  SurfaceMesh kept;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    if (triangles[find(mesh.indices[t])] < std::max(threshold, 1u)) continue;
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = mesh.indices[t + static_cast<std::size_t>(c)];
      if (remap[v] == UINT32_MAX) {
        remap[v] = static_cast<std::uint32_t>(kept.positions.size());
        kept.positions.push_back(mesh.positions[v]);
        kept.normals.push_back(mesh.normals[v]);
      }
      kept.indices.push_back(remap[v]);
    }
  }
  mesh = std::move(kept);
}

}  // namespace

PrimitiveBlocks::PrimitiveBlocks(const MeshDomain& domain, int blockCells, float margin)
    : origin_(domain.minimum), blockSize_(domain.cellSize * static_cast<float>(blockCells)) {
  const glm::vec3 extent = domain.maximum - domain.minimum;
  for (int axis = 0; axis < 3; ++axis) {
    counts_[axis] = std::max(1, static_cast<int>(std::ceil(extent[axis] / blockSize_)) + 1);
  }
  std::vector<Bounds> bounds;
  bounds.reserve(domain.primitives.size());
  for (const Primitive& primitive : domain.primitives)
    bounds.push_back(primitiveBounds(primitive, 0));
  const std::size_t blockCount = static_cast<std::size_t>(counts_[0]) * counts_[1] * counts_[2];
  begin_.reserve(blockCount + 1);
  for (int bz = 0; bz < counts_[2]; ++bz) {
    for (int by = 0; by < counts_[1]; ++by) {
      for (int bx = 0; bx < counts_[0]; ++bx) {
        begin_.push_back(static_cast<std::uint32_t>(indices_.size()));
        Bounds box;
        box.minimum =
            origin_ +
            glm::vec3(static_cast<float>(bx), static_cast<float>(by), static_cast<float>(bz)) *
                blockSize_ -
            glm::vec3(margin);
        box.maximum = box.minimum + glm::vec3(blockSize_ + 2.0f * margin);
        for (std::size_t p = 0; p < bounds.size(); ++p) {
          if (bounds[p].overlaps(box)) indices_.push_back(static_cast<std::uint16_t>(p));
        }
      }
    }
  }
  begin_.push_back(static_cast<std::uint32_t>(indices_.size()));
}

std::span<const std::uint16_t> PrimitiveBlocks::block(int bx, int by, int bz) const {
  const std::size_t b =
      (static_cast<std::size_t>(bz) * counts_[1] + static_cast<std::size_t>(by)) * counts_[0] +
      static_cast<std::size_t>(bx);
  return {indices_.data() + begin_[b], begin_[b + 1] - begin_[b]};
}

std::span<const std::uint16_t> PrimitiveBlocks::near(glm::vec3 p) const {
  int b[3];
  for (int axis = 0; axis < 3; ++axis) {
    const int i = static_cast<int>(std::floor((p[axis] - origin_[axis]) / blockSize_));
    b[axis] = std::clamp(i, 0, counts_[axis] - 1);
  }
  return block(b[0], b[1], b[2]);
}

glm::vec3 fieldGradient(std::span<const Primitive> primitives,
                        std::span<const std::uint16_t> active, glm::vec3 p, float step) {
  glm::vec3 g;
  for (int axis = 0; axis < 3; ++axis) {
    glm::vec3 offset(0.0f);
    offset[axis] = step;
    g[axis] = evaluateField(primitives, active, p + offset) -
              evaluateField(primitives, active, p - offset);
  }
  return g / (2.0f * step);
}

SurfaceMesh meshSurface(const MeshDomain& domain, float keepFraction) {
  Grid grid;
  grid.origin = domain.minimum;
  grid.h = domain.cellSize;
  for (int axis = 0; axis < 3; ++axis) {
    grid.n[axis] =
        static_cast<int>(std::ceil((domain.maximum[axis] - domain.minimum[axis]) / grid.h)) + 1;
  }
  const std::span<const Primitive> primitives = domain.primitives;
  const PrimitiveBlocks blocks(domain, kBlockPoints, 3.0f * grid.h);

  // 1. The field at the grid points, block by block.
  std::vector<float> field(static_cast<std::size_t>(grid.n[0]) * grid.n[1] * grid.n[2], kOutside);
  const int blockCount[3] = {ceilDiv(grid.n[0], kBlockPoints), ceilDiv(grid.n[1], kBlockPoints),
                             ceilDiv(grid.n[2], kBlockPoints)};
  for (int bz = 0; bz < blockCount[2]; ++bz) {
    for (int by = 0; by < blockCount[1]; ++by) {
      for (int bx = 0; bx < blockCount[0]; ++bx) {
        const std::span<const std::uint16_t> list = blocks.block(bx, by, bz);
        if (!hasSolid(primitives, list)) continue;  // stays outside
        const int lo[3] = {bx * kBlockPoints, by * kBlockPoints, bz * kBlockPoints};
        const int hi[3] = {std::min(lo[0] + kBlockPoints, grid.n[0]),
                           std::min(lo[1] + kBlockPoints, grid.n[1]),
                           std::min(lo[2] + kBlockPoints, grid.n[2])};
        const glm::vec3 a = grid.point(lo[0], lo[1], lo[2]);
        const glm::vec3 b = grid.point(hi[0] - 1, hi[1] - 1, hi[2] - 1);
        // Half the diagonal of the block grown by one cell: the cells between blocks count.
        const float radius = 0.5f * glm::length(b - a) + 1.8f * grid.h;
        const float centre = evaluateField(primitives, list, 0.5f * (a + b));
        if (std::fabs(centre) > kLipschitz * radius) {
          const float fill = centre > 0.0f ? kOutside : -kOutside;
          for (int k = lo[2]; k < hi[2]; ++k)
            for (int j = lo[1]; j < hi[1]; ++j)
              for (int i = lo[0]; i < hi[0]; ++i) field[grid.at(i, j, k)] = fill;
          continue;
        }
        for (int k = lo[2]; k < hi[2]; ++k)
          for (int j = lo[1]; j < hi[1]; ++j)
            for (int i = lo[0]; i < hi[0]; ++i)
              field[grid.at(i, j, k)] = evaluateField(primitives, list, grid.point(i, j, k));
      }
    }
  }

  // 2. One vertex per crossed cell, at the mean of its edges' crossings.
  const int cells[3] = {grid.n[0] - 1, grid.n[1] - 1, grid.n[2] - 1};
  std::vector<std::int32_t> cellVertex(static_cast<std::size_t>(cells[0]) * cells[1] * cells[2],
                                       -1);
  auto cellAt = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * cells[1] + static_cast<std::size_t>(j)) * cells[0] +
           static_cast<std::size_t>(i);
  };
  static constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                        {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  static constexpr int kEdge[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                       {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  SurfaceMesh mesh;
  std::vector<std::array<int, 3>> vertexCell;
  for (int k = 0; k < cells[2]; ++k) {
    for (int j = 0; j < cells[1]; ++j) {
      for (int i = 0; i < cells[0]; ++i) {
        float value[8];
        int inside = 0;
        for (int c = 0; c < 8; ++c) {
          value[c] = field[grid.at(i + kCorner[c][0], j + kCorner[c][1], k + kCorner[c][2])];
          inside += value[c] < 0.0f ? 1 : 0;
        }
        if (inside == 0 || inside == 8) continue;
        glm::vec3 sum(0.0f);
        int crossings = 0;
        for (const auto& edge : kEdge) {
          const float v0 = value[edge[0]], v1 = value[edge[1]];
          if ((v0 < 0.0f) == (v1 < 0.0f)) continue;
          const float t = v0 / (v0 - v1);
          const glm::vec3 p0(kCorner[edge[0]][0], kCorner[edge[0]][1], kCorner[edge[0]][2]);
          const glm::vec3 p1(kCorner[edge[1]][0], kCorner[edge[1]][1], kCorner[edge[1]][2]);
          sum += p0 + t * (p1 - p0);
          ++crossings;
        }
        cellVertex[cellAt(i, j, k)] = static_cast<std::int32_t>(mesh.positions.size());
        mesh.positions.push_back(grid.point(i, j, k) +
                                 sum / static_cast<float>(crossings) * grid.h);
        vertexCell.push_back({i, j, k});
      }
    }
  }

  // 3. A quad around every crossed grid edge, wound so that its front faces outward.
  auto emitQuad = [&](std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d, bool flip) {
    if (a < 0 || b < 0 || c < 0 || d < 0) return;
    if (flip) std::swap(b, d);
    const auto ua = static_cast<std::uint32_t>(a), ub = static_cast<std::uint32_t>(b),
               uc = static_cast<std::uint32_t>(c), ud = static_cast<std::uint32_t>(d);
    // Split along the shorter diagonal.
    if (glm::length(mesh.positions[ua] - mesh.positions[uc]) <=
        glm::length(mesh.positions[ub] - mesh.positions[ud])) {
      mesh.indices.insert(mesh.indices.end(), {ua, ub, uc, ua, uc, ud});
    } else {
      mesh.indices.insert(mesh.indices.end(), {ua, ub, ud, ub, uc, ud});
    }
  };
  for (int k = 0; k < grid.n[2]; ++k) {
    for (int j = 0; j < grid.n[1]; ++j) {
      for (int i = 0; i < grid.n[0]; ++i) {
        const bool in0 = field[grid.at(i, j, k)] < 0.0f;
        if (i + 1 < grid.n[0] && j >= 1 && k >= 1 && j < cells[1] && k < cells[2] &&
            in0 != (field[grid.at(i + 1, j, k)] < 0.0f)) {
          emitQuad(cellVertex[cellAt(i, j - 1, k - 1)], cellVertex[cellAt(i, j, k - 1)],
                   cellVertex[cellAt(i, j, k)], cellVertex[cellAt(i, j - 1, k)], !in0);
        }
        if (j + 1 < grid.n[1] && i >= 1 && k >= 1 && i < cells[0] && k < cells[2] &&
            in0 != (field[grid.at(i, j + 1, k)] < 0.0f)) {
          emitQuad(cellVertex[cellAt(i - 1, j, k - 1)], cellVertex[cellAt(i - 1, j, k)],
                   cellVertex[cellAt(i, j, k)], cellVertex[cellAt(i, j, k - 1)], !in0);
        }
        if (k + 1 < grid.n[2] && i >= 1 && j >= 1 && i < cells[0] && j < cells[1] &&
            in0 != (field[grid.at(i, j, k + 1)] < 0.0f)) {
          emitQuad(cellVertex[cellAt(i - 1, j - 1, k)], cellVertex[cellAt(i, j - 1, k)],
                   cellVertex[cellAt(i, j, k)], cellVertex[cellAt(i - 1, j, k)], !in0);
        }
      }
    }
  }

  // 4. Onto the surface: Newton steps along the gradient, kept near the vertex's cell so that a
  // vertex never jumps to a neighbouring surface (between two fingers), then the normal.
  const float step = 0.25f * grid.h;
  mesh.normals.resize(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::vec3 cellMin =
        grid.point(vertexCell[v][0], vertexCell[v][1], vertexCell[v][2]) - glm::vec3(0.5f * grid.h);
    const glm::vec3 cellMax = cellMin + glm::vec3(2.0f * grid.h);
    glm::vec3 p = mesh.positions[v];
    const std::span<const std::uint16_t> list = blocks.near(p);
    for (int iteration = 0; iteration < 3; ++iteration) {
      const float f = evaluateField(primitives, list, p);
      const glm::vec3 g = fieldGradient(primitives, list, p, step);
      const float g2 = glm::dot(g, g);
      if (g2 < 1e-12f) break;
      p = glm::clamp(p - f * g / g2, cellMin, cellMax);
      if (std::fabs(f) < 1e-5f) break;
    }
    mesh.positions[v] = p;
    const glm::vec3 g = fieldGradient(primitives, list, p, step);
    const float length = glm::length(g);
    mesh.normals[v] = length > 1e-9f ? g / length : glm::vec3(0.0f, 1.0f, 0.0f);
  }

  if (!mesh.indices.empty()) dropSmallComponents(mesh, keepFraction);
  return mesh;
}

void projectToSurface(SurfaceMesh& mesh, const MeshDomain& domain, float maxStep) {
  const PrimitiveBlocks blocks(domain, kBlockPoints, 3.0f * domain.cellSize);
  const std::span<const Primitive> primitives = domain.primitives;
  const float step = 0.25f * domain.cellSize;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::vec3 start = mesh.positions[v];
    glm::vec3 p = start;
    const std::span<const std::uint16_t> list = blocks.near(p);
    glm::vec3 g(0.0f);
    for (int iteration = 0; iteration < 2; ++iteration) {
      const float f = evaluateField(primitives, list, p);
      g = fieldGradient(primitives, list, p, step);
      const float g2 = glm::dot(g, g);
      if (g2 < 1e-12f) break;
      p -= f * g / g2;
      const glm::vec3 moved = p - start;
      if (glm::length(moved) > maxStep) p = start + moved * (maxStep / glm::length(moved));
    }
    mesh.positions[v] = p;
    g = fieldGradient(primitives, list, p, step);
    const float length = glm::length(g);
    if (length > 1e-9f) mesh.normals[v] = g / length;
  }
}

float surfaceDeviation(const SurfaceMesh& mesh, const MeshDomain& domain) {
  const PrimitiveBlocks blocks(domain, kBlockPoints, 3.0f * domain.cellSize);
  const std::span<const Primitive> primitives = domain.primitives;
  const float step = 0.25f * domain.cellSize;
  float largest = 0.0f;
  const auto distance = [&](glm::vec3 p) {
    const std::span<const std::uint16_t> list = blocks.near(p);
    const float g = glm::length(fieldGradient(primitives, list, p, step));
    return g > 1e-6f ? std::fabs(evaluateField(primitives, list, p)) / g : 0.0f;
  };
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const glm::vec3 a = mesh.positions[mesh.indices[i]], b = mesh.positions[mesh.indices[i + 1]],
                    c = mesh.positions[mesh.indices[i + 2]];
    for (const glm::vec3 p : {(a + b + c) / 3.0f, 0.5f * (a + b), 0.5f * (b + c), 0.5f * (c + a)}) {
      largest = std::max(largest, distance(p));
    }
  }
  return largest;
}

}  // namespace signwright::avatar
