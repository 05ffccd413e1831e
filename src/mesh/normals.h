#pragma once
// Vertex normals of a deformed surface, recomputed from its positions.
#include <array>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.h"

namespace handrig {

/// Area-weighted vertex normals (unit length; (0,0,0) for a vertex in no triangle of non-zero
/// area). `positions` has V entries, `triangles` index them counter-clockwise seen from outside.
std::vector<glm::dvec3> vertex_normals(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles);

/// Replaces `mesh`'s normals, if it has any, by vertex normals of its current positions (one per
/// vertex, indexed like the triangles), so an OBJ written after a deformation shades correctly.
void refresh_normals(Mesh& mesh);

}  // namespace handrig
