#pragma once
// Where the posed skin runs into itself: pairs of faces that intersect, and vertices that ended up
// inside the skin (mesh_queries.h; CGAL inside its .cpp).
#include <span>

#include "mesh/mesh.h"

namespace handrig::quality {

struct SkinContacts {
  long intersecting_pairs = 0;  ///< pairs of triangles crossing other than at a shared vertex or edge
  long inside_vertices = 0;     ///< vertices that another part of the skin encloses
};

/// The contacts of the welded skin `welded` (closed, one vertex per position) at `positions` (its
/// vertices' posed positions). Positions must be finite.
SkinContacts skin_contacts(const Mesh& welded, std::span<const glm::dvec3> positions);

}  // namespace handrig::quality
