#pragma once
// CGAL's own natural-neighbour functions, the independent reference handrig's are tested and
// benchmarked against. CGAL stays inside cgal_reference.cpp.
#include <memory>
#include <span>
#include <vector>

#include "dffd/sibson.h"
#include "mesh/mesh.h"

namespace handrig::testing {

/// CGAL::sibson_natural_neighbor_coordinates_3 over a CGAL Delaunay triangulation of `points`.
class CgalSibson {
 public:
  explicit CgalSibson(std::span<const glm::dvec3> points);
  ~CgalSibson();

  /// Normalised coordinates of x sorted by point index; false where CGAL fails (outside the hull
  /// or on it). Uses the previous query's cell as the start of point location.
  bool coordinates(const glm::dvec3& x, std::vector<NeighborWeight>& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// CGAL::farin_c1_interpolation of one scalar function with values f and gradients g at the
/// points, at normalised coordinates `coords` (ids index points, f and g).
double cgal_farin(std::span<const NeighborWeight> coords, std::span<const glm::dvec3> points, std::span<const double> f,
                  std::span<const glm::dvec3> g);

/// The circumcentre of (p, q, r, s) computed exactly (CGAL's exact kernel), rounded to doubles.
glm::dvec3 exact_circumcenter(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r, const glm::dvec3& s);

/// Per point of `points`: 1 when CGAL::Side_of_triangle_mesh puts it strictly inside `mesh`
/// (a valid Surface_mesh), else 0.
std::vector<char> cgal_inside(const Mesh& mesh, std::span<const glm::dvec3> points);

}  // namespace handrig::testing
