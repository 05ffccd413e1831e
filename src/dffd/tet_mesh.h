#pragma once
// A Delaunay tetrahedralisation flattened into arrays: what the Sibson queries read, from any number
// of threads at once. No CGAL type appears here.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace handrig {

/// The planes of one cell's facets, for Watson's decomposition (sibson.cpp). normal[i]: a normal of
/// the facet opposite vertex i, the cross product of its edges from its lowest-indexed point, the
/// cell's vertex anchor[i] (so both cells that share a facet get the same bits, up to sign);
/// det[k]: the determinant of the normals of the three facets through vertex k, in the order
/// (k, b, c, d) of an even permutation of the cell's vertices.
struct FacetPlanes {
  std::array<glm::dvec3, 4> normal;
  std::array<double, 4> det;
  std::array<std::int8_t, 4> anchor;
};

/// A cell's circumsphere as the Sibson queries test it, in one cache line: x is inside when
/// |x - center|^2 - squared_radius is negative, and that value is within
/// error_slope |x - center|_1 + error_offset + 8 eps |x - center|^2 of the exact sphere's (see
/// cell_sphere()), so the in-sphere test is decided in floating point away from the sphere.
struct alignas(64) CellSphere {
  glm::dvec3 center;
  double squared_radius = 0;
  double error_slope = 0;
  double error_offset = 0;
};

/// Finite tetrahedra of a 3D Delaunay triangulation of `points`.
/// - cells[c]: 4 point indices, positively oriented, in CGAL's vertex order (so CGAL's
///   next_around_edge table applies to the local indices);
/// - neighbors[c][i]: the cell opposite vertex i, or -1 across a convex-hull facet;
/// - spheres[c]: c's circumsphere (its centre is a Voronoi vertex);
/// - planes[c]: its facets' planes.
struct TetMesh {
  std::vector<glm::dvec3> points;
  std::vector<std::array<int, 4>> cells;
  std::vector<std::array<int, 4>> neighbors;
  std::vector<CellSphere> spheres;
  std::vector<FacetPlanes> planes;

  std::size_t cell_count() const { return cells.size(); }
};

/// The circumcentre of the tetrahedron (p0, p1, p2, p3), computed in extended precision and rounded:
/// Watson's decomposition (sibson.cpp) puts the new Voronoi vertices on lines through it, so its
/// error reaches the coordinates amplified where x is near a facet's plane.
glm::dvec3 circumcenter(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& p3);

/// Bound on |c - c*| for the rounded circumcentre c of the tetrahedron (p0, p1, p2, p3): the residual
/// of the centre's linear system through the norm of the inverse, with rounding allowances, doubled.
double center_error(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& p3, const glm::dvec3& c);

/// The circumsphere of the tetrahedron (p0, p1, p2, p3), with its error bound.
CellSphere cell_sphere(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& p3);

/// Even permutations (k, b, c, d) of a cell's local vertex indices, one per choice of k.
inline constexpr int kEvenPermutations[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};

/// The facet planes of cell `cell` of `t` (t.points and t.cells set).
FacetPlanes facet_planes(const TetMesh& t, int cell);

}  // namespace handrig
