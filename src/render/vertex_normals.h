#pragma once
// Vertex normals of a triangle mesh, recomputed from (deformed) positions every frame.
#include <array>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace handrig::render {

/// Area-weighted vertex normals: each vertex's is the normalised sum of the cross products
/// (b - a) x (c - a) of its triangles (twice their area times their unit normal), so it points
/// outwards for counter-clockwise triangles. A vertex in no triangle, or only in degenerate ones,
/// gets (0, 0, 1). V unit vectors as floats, ready to upload.
std::vector<std::array<float, 3>> area_weighted_normals(std::span<const glm::dvec3> positions,
                                                        std::span<const std::array<int, 3>> triangles);

}  // namespace handrig::render
