#include "rig/circumsphere_test.h"

#include <cmath>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace handrig {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
constexpr double kEps = 0x1p-52;
Point point(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

}  // namespace

bool inside_circumsphere(const TetMesh& t, int cell, const glm::dvec3& x) {
  const CellSphere& s = t.spheres[cell];
  const glm::dvec3 d = x - s.center;
  const double d2 = glm::dot(d, d);
  const double value = d2 - s.squared_radius;
  const double bound = s.error_slope * (std::abs(d.x) + std::abs(d.y) + std::abs(d.z)) + s.error_offset + 8 * kEps * d2;
  if (value < -bound) return true;
  if (value > bound) return false;
  // Cells are positively oriented (tet_mesh.h): the positive side of their oriented sphere is inside.
  const auto& v = t.cells[cell];
  return CGAL::side_of_oriented_sphere(point(t.points[v[0]]), point(t.points[v[1]]), point(t.points[v[2]]), point(t.points[v[3]]),
                                       point(x)) == CGAL::ON_POSITIVE_SIDE;
}

double circumsphere_query_radius2(const CellSphere& s) {
  const double r = 2 * std::sqrt(s.squared_radius);
  return s.squared_radius + s.error_slope * std::sqrt(3.0) * r + s.error_offset + 8 * kEps * r * r;
}

}  // namespace handrig
