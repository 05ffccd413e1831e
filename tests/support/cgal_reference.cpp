#include "support/cgal_reference.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/interpolation_functions.h>
#include <CGAL/natural_neighbor_coordinates_3.h>

#include <algorithm>

namespace handrig::testing {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, CGAL::Delaunay_triangulation_cell_base_3<K>>;
using DT = CGAL::Delaunay_triangulation_3<K, Tds>;

// The minimal traits farin_c1_interpolation needs in 3D.
struct FarinTraits {
  using FT = double;
  using Point_d = K::Point_3;
  using Weighted_point_d = K::Weighted_point_3;
  using Vector_d = K::Vector_3;
  K::Construct_vector_3 construct_vector_d_object() const { return {}; }
  K::Construct_point_3 construct_point_d_object() const { return {}; }
};

}  // namespace

struct CgalSibson::Impl {
  DT dt;
  DT::Cell_handle hint;
};

CgalSibson::CgalSibson(std::span<const glm::dvec3> points) : impl_(std::make_unique<Impl>()) {
  std::vector<std::pair<K::Point_3, int>> input;
  for (std::size_t i = 0; i < points.size(); ++i)
    input.emplace_back(K::Point_3(points[i].x, points[i].y, points[i].z), static_cast<int>(i));
  impl_->dt.insert(input.begin(), input.end());
}

CgalSibson::~CgalSibson() = default;

bool CgalSibson::coordinates(const glm::dvec3& x, std::vector<NeighborWeight>& out) {
  out.clear();
  std::vector<std::pair<DT::Vertex_handle, double>> coords;
  double norm = 0;
  const K::Point_3 q(x.x, x.y, x.z);
  const auto result = CGAL::sibson_natural_neighbor_coordinates_3(impl_->dt, q, std::back_inserter(coords), norm,
                                                                  impl_->hint);
  if (!coords.empty()) impl_->hint = coords.front().first->cell();
  if (!result.third) return false;
  for (const auto& [v, u] : coords) out.push_back({v->info(), u / norm});
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return true;
}

double cgal_farin(std::span<const NeighborWeight> coords, std::span<const glm::dvec3> points, std::span<const double> f,
                  std::span<const glm::dvec3> g) {
  std::vector<std::pair<K::Point_3, double>> c;
  for (const auto& e : coords) c.emplace_back(K::Point_3(points[e.id].x, points[e.id].y, points[e.id].z), e.u);
  auto index_of = [&](const K::Point_3& p) {
    for (const auto& e : coords)
      if (points[e.id] == glm::dvec3{p.x(), p.y(), p.z()}) return e.id;
    return -1;
  };
  auto value = [&](const K::Point_3& p) { return std::make_pair(f[index_of(p)], true); };
  auto gradient = [&](const K::Point_3& p) {
    const glm::dvec3& d = g[index_of(p)];
    return std::make_pair(K::Vector_3(d.x, d.y, d.z), true);
  };
  return CGAL::farin_c1_interpolation(c.begin(), c.end(), 1.0, K::Point_3(0, 0, 0), value, gradient, FarinTraits())
      .first;
}

glm::dvec3 exact_circumcenter(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r, const glm::dvec3& s) {
  using E = CGAL::Exact_predicates_exact_constructions_kernel;
  auto P = [](const glm::dvec3& v) { return E::Point_3(v.x, v.y, v.z); };
  const E::Point_3 c = CGAL::circumcenter(P(p), P(q), P(r), P(s));
  return {CGAL::to_double(c.x()), CGAL::to_double(c.y()), CGAL::to_double(c.z())};
}

std::vector<char> cgal_inside(const Mesh& mesh, std::span<const glm::dvec3> points) {
  using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
  SurfaceMesh surface;
  for (const glm::dvec3& p : mesh.positions) surface.add_vertex({p.x, p.y, p.z});
  for (const auto& t : mesh.triangles)
    surface.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]), SurfaceMesh::Vertex_index(t[2]));
  const CGAL::Side_of_triangle_mesh<SurfaceMesh, K> side(surface);
  std::vector<char> out;
  out.reserve(points.size());
  for (const glm::dvec3& p : points) out.push_back(side(K::Point_3(p.x, p.y, p.z)) == CGAL::ON_BOUNDED_SIDE);
  return out;
}

}  // namespace handrig::testing
