#include "dffd/in_circumsphere.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace handrig {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
Kernel::Point_3 point(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

}  // namespace

bool inside_circumsphere_exact(const TetMesh& t, int cell, const glm::dvec3& x) {
  // Cells are positively oriented (tet_mesh.h): the positive side of their oriented sphere is inside.
  const auto& v = t.cells[cell];
  return CGAL::side_of_oriented_sphere(point(t.points[v[0]]), point(t.points[v[1]]), point(t.points[v[2]]), point(t.points[v[3]]),
                                       point(x)) == CGAL::ON_POSITIVE_SIDE;
}

double circumsphere_query_radius2(const CellSphere& s) {
  constexpr double eps = 0x1p-52;
  const double r = 2 * std::sqrt(s.squared_radius);
  return s.squared_radius + s.error_slope * std::sqrt(3.0) * r + s.error_offset + 8 * eps * r * r;
}

}  // namespace handrig
