#pragma once
// Whether a place lies strictly inside a Delaunay cell's circumsphere: a floating-point filter on
// the stored sphere (TetMesh's CellSphere), and CGAL's exact predicate within its error bound.
// The Sibson queries decide their conflict regions with it; the auto-rig's repair pass asks the
// inverse question (which skin lies inside this cell's sphere) with the same answers.
#include <cmath>

#include <glm/glm.hpp>

#include "dffd/tet_mesh.h"

namespace handrig {

/// The exact in-sphere test of cell `cell` of `t` for `x` (CGAL's side_of_oriented_sphere).
bool inside_circumsphere_exact(const TetMesh& t, int cell, const glm::dvec3& x);

/// True when `x` is strictly inside the circumsphere of cell `cell` of `t` (on the sphere: false).
/// Exact: the same answer for a cell of the same four points in any triangulation.
inline bool inside_circumsphere(const TetMesh& t, int cell, const glm::dvec3& x) {
  constexpr double eps = 0x1p-52;
  const CellSphere& s = t.spheres[cell];
  const glm::dvec3 d = x - s.center;
  const double d2 = glm::dot(d, d);
  const double value = d2 - s.squared_radius;
  const double bound = s.error_slope * (std::abs(d.x) + std::abs(d.y) + std::abs(d.z)) + s.error_offset + 8 * eps * d2;
  if (value < -bound) return true;
  if (value > bound) return false;
  return inside_circumsphere_exact(t, cell, x);
}

/// The squared radius of a ball about the cell's stored sphere centre that holds every place
/// inside_circumsphere() accepts (the filter's error bound at twice the radius, added).
double circumsphere_query_radius2(const CellSphere& s);

}  // namespace handrig
