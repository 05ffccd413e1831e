#pragma once
// A Delaunay tetrahedralisation flattened into arrays: what the Sibson queries read, from any number
// of threads at once. No CGAL type appears here.
#include <array>
#include <cstdint>
#include <vector>

#include "dffd/vec3.h"

namespace handrig {

/// Finite tetrahedra of a 3D Delaunay triangulation of `points`.
/// - cells[c]: 4 point indices, positively oriented, in CGAL's vertex order (so CGAL's
///   next_around_edge table applies to the local indices);
/// - neighbors[c][i]: the cell opposite vertex i, or -1 across a convex-hull facet;
/// - mirror[c][i]: where c sits in its neighbour's list, so a shared facet is found from both sides;
/// - circumcenters[c]: the centre of c's circumsphere (a Voronoi vertex).
struct TetMesh {
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> cells;
  std::vector<std::array<int, 4>> neighbors;
  /// mirror[c][i]: the index of c among the neighbours of neighbors[c][i] (-1 across the hull).
  std::vector<std::array<std::int8_t, 4>> mirror;
  std::vector<Vec3> circumcenters;
  /// A bound on the distance between circumcenters[c] (rounded) and the exact centre, so that the
  /// in-sphere test can be decided in floating point away from the sphere (see center_error()).
  std::vector<double> center_errors;

  std::size_t cell_count() const { return cells.size(); }
};

/// Bound on |c - c*| for the rounded circumcentre c of the tetrahedron (p0, p1, p2, p3): the residual
/// of the centre's linear system through the norm of the inverse, with rounding allowances, doubled.
double center_error(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vec3& c);

}  // namespace handrig
