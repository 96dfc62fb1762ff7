#pragma once
// Coarser levels of detail for an avatar file's meshes, made at run time by mesh simplification:
// quadric-error half-edge collapses (Garland and Heckbert, "Surface Simplification Using Quadric
// Error Metrics", SIGGRAPH 1997, with each vertex moved onto a neighbour instead of a new point),
// so that every vertex a coarser level keeps is one of the file's own, with its skin weights, uv,
// colour, normal and morph deltas unchanged. Vertices on a uv or normal seam (one position, several
// vertices), on a mesh's open border or on a non-manifold edge never move, so the meshes of
// different levels still meet without cracks and seams stay where the file put them.

#include <span>
#include <vector>

#include "signwright/kernel/plugin/body_model.hpp"

namespace signwright::avatar {

// The error tolerances of the coarser levels, metres, finest first: level k + 1 collapses while
// the quadric error (root mean square distance to the merged triangles' planes, plus the skin
// weight, colour and morph differences it would smear) stays within kSimplifyTolerances[k]. The
// renderer picks a level per mesh by the deviation measured afterwards (SkinnedMesh::deviation).
inline constexpr float kSimplifyTolerances[] = {0.0005f, 0.001f, 0.002f, 0.004f};

// The coarser levels of `fine` (level 0), one per tolerance, each with the same meshes in the same
// order and the morph targets of the vertices it keeps. Every mesh states its deviation: the
// largest distance, in the rest pose, from its triangles' centres and edge midpoints to the fine
// mesh's surface and from the fine mesh's vertices to its surface (its own vertices are the fine
// mesh's).
std::vector<plugin::LevelOfDetail> simplifiedLevels(const plugin::LevelOfDetail& fine,
                                                    std::span<const float> tolerances);

}  // namespace signwright::avatar
