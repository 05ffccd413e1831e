#pragma once
// Geometric questions about closed triangle meshes: does the surface cross itself, is a point
// inside, how much does it enclose. CGAL (AABB trees, self-intersection tests) stays inside
// mesh_queries.cpp.
#include <cstddef>
#include <memory>
#include <span>

#include "mesh/mesh.h"

namespace handrig {

/// True when two triangles of `mesh` intersect other than by sharing a vertex or an edge
/// (CGAL::Polygon_mesh_processing::does_self_intersect). Throws std::invalid_argument when a
/// triangle refers to a missing vertex.
bool mesh_self_intersects(const Mesh& mesh);

/// The number of pairs of triangles of `mesh` that intersect other than by sharing a vertex or an
/// edge (CGAL::Polygon_mesh_processing::self_intersections).
std::size_t self_intersecting_pairs(const Mesh& mesh);

/// Signed volume enclosed by a closed mesh, mesh units cubed: positive when its triangles are
/// counter-clockwise seen from outside.
double enclosed_volume(const Mesh& mesh);
/// The same with the mesh's triangles at `positions` (an entry per vertex of `mesh`); for an open
/// mesh, its change between two sets of positions does not depend on the origin while the open
/// edges stay where they are.
double enclosed_volume(const Mesh& mesh, std::span<const glm::dvec3> positions);

/// Point-in-solid queries against a closed mesh: by the exact parity of a ray's crossings on a
/// grid of columns (O(triangles) to build) when every edge is shared by two triangles oriented
/// alike, else (and where the rays along the axes meet edges or vertices) by
/// CGAL::Side_of_triangle_mesh over an AABB tree; the answers are the same. The mesh is copied: it
/// may change or go away afterwards.
class MeshInsideTest {
 public:
  explicit MeshInsideTest(const Mesh& mesh);
  ~MeshInsideTest();
  MeshInsideTest(const MeshInsideTest&) = delete;
  MeshInsideTest& operator=(const MeshInsideTest&) = delete;

  /// True when p is strictly inside the surface (false on it or outside).
  bool contains(const glm::dvec3& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-off MeshInsideTest(mesh).contains(p).
bool point_inside_mesh(const Mesh& mesh, const glm::dvec3& p);

}  // namespace handrig
