// CGAL's Mesh_3 on an implicit domain with a protected feature curve, behind the CGAL-free
// implicit_surface_mesher.h. Only surface criteria are set: the volume is not refined.
#include "mesh/implicit_surface_mesher.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_domain_with_polyline_features_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace handrig {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using ImplicitDomain = CGAL::Labeled_mesh_domain_3<K>;
using Domain = CGAL::Mesh_domain_with_polyline_features_3<ImplicitDomain>;
using Triangulation = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using Complex = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation, Domain::Corner_index,
                                                        Domain::Curve_index>;
using Criteria = CGAL::Mesh_criteria_3<Triangulation>;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

constexpr double kPi = 3.14159265358979323846;

Point to_point(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
glm::dvec3 to_vec(const Point& p) { return {p.x(), p.y(), p.z()}; }

/// Throws when f is not positive all over the bounding sphere (sampled at Fibonacci points):
/// Mesh_3 would otherwise refine the surface where it leaves the ball without end.
void check_bound(const ImplicitFunction& f, const ImplicitMeshingOptions& o) {
  constexpr int samples = 4000;
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int i = 0; i < samples; ++i) {
    const double z = 1 - 2 * (i + 0.5) / samples, r = std::sqrt(1 - z * z);
    const glm::dvec3 p = o.bound_center + glm::dvec3{r * std::cos(golden * i), r * std::sin(golden * i), z} * o.bound_radius;
    if (!(f(p) > 0)) throw std::invalid_argument("mesh_implicit_solid: the solid reaches the bounding sphere");
  }
}

/// The border of the cut: where rays in the plane from the cut centre first leave {f < 0},
/// one every `spacing` / 4 of arc or closer, as a closed polyline (first point repeated).
std::vector<Point> cut_border(const ImplicitFunction& f, const ImplicitMeshingOptions& o) {
  const glm::dvec3 n = o.cut_normal;
  const glm::dvec3 e1 = std::abs(n.x) < 0.9 ? glm::cross(n, glm::dvec3{1, 0, 0}) : glm::cross(n, glm::dvec3{0, 1, 0});
  const glm::dvec3 u = glm::normalize(e1), v = glm::cross(n, u);
  const double step = o.facet_size / 8;
  const auto leave = [&](const glm::dvec3& d) {
    double inside = 0, r = step;
    while (f(o.cut_center + d * r) < 0) {
      inside = r;
      r += step;
      if (r > 2 * o.bound_radius) throw std::invalid_argument("mesh_implicit_solid: the cut is not bounded");
    }
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (inside + r);
      (f(o.cut_center + d * mid) < 0 ? inside : r) = mid;
    }
    return 0.5 * (inside + r);
  };
  // Count the samples from a first estimate of the perimeter.
  double perimeter = 0, previous = leave(u);
  for (int i = 1; i <= 64; ++i) {
    const double a = 2 * kPi * i / 64, r = leave(u * std::cos(a) + v * std::sin(a));
    perimeter += std::abs(r - previous) + 0.5 * (r + previous) * 2 * kPi / 64;
    previous = r;
  }
  const int count = std::max(64, static_cast<int>(std::ceil(4 * perimeter / o.facet_size)));
  std::vector<Point> polyline;
  for (int i = 0; i < count; ++i) {
    const double a = 2 * kPi * i / count;
    const glm::dvec3 d = u * std::cos(a) + v * std::sin(a);
    polyline.push_back(to_point(o.cut_center + d * leave(d)));
  }
  polyline.push_back(polyline.front());
  return polyline;
}

Mesh to_mesh(const SurfaceMesh& surface) {
  Mesh mesh;
  mesh.positions.reserve(surface.number_of_vertices());
  for (auto v : surface.vertices()) mesh.positions.push_back(to_vec(surface.point(v)));
  mesh.triangles.reserve(surface.number_of_faces());
  for (auto f : surface.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(surface.halfedge(f), surface)) t[k++] = static_cast<int>(v.idx());
    mesh.triangles.push_back(t);
  }
  return mesh;
}

}  // namespace

Mesh mesh_implicit_solid(const ImplicitFunction& f, const ImplicitMeshingOptions& options) {
  if (!(options.facet_size > 0) || !(options.approximation > 0) || !(options.bound_radius > 0))
    throw std::invalid_argument("mesh_implicit_solid: sizes must be positive");
  if (!(glm::length(options.cut_normal) > 0)) throw std::invalid_argument("mesh_implicit_solid: zero cut normal");
  ImplicitMeshingOptions o = options;
  o.cut_normal = glm::normalize(options.cut_normal);
  o.cut_offset = options.cut_offset / glm::length(options.cut_normal);
  if (std::abs(glm::dot(o.cut_center, o.cut_normal) - o.cut_offset) > 1e-9 * o.bound_radius || !(f(o.cut_center) < 0))
    throw std::invalid_argument("mesh_implicit_solid: the cut centre must be inside the solid, on the plane");
  check_bound(f, o);

  // The cut solid: inside f and on the kept side of the plane; its sharp edge is protected.
  const std::function<K::FT(const Point&)> cut_solid = [&f, &o](const Point& p) {
    const glm::dvec3 q = to_vec(p);
    return std::max(f(q), o.cut_offset - glm::dot(q, o.cut_normal));
  };
  CGAL::Random rng(o.seed);
  CGAL::get_default_random() = CGAL::Random(o.seed);
  namespace params = CGAL::parameters;
  Domain domain(ImplicitDomain::create_implicit_mesh_domain(
      cut_solid, K::Sphere_3(to_point(o.bound_center), o.bound_radius * o.bound_radius),
      params::relative_error_bound = 1e-6, params::p_rng = &rng));
  std::vector<std::vector<Point>> features{cut_border(f, o)};
  domain.add_features(features.begin(), features.end());

  const Criteria criteria(params::edge_size = o.facet_size, params::facet_angle = 30,
                          params::facet_size = o.facet_size, params::facet_distance = o.approximation);
  const Complex complex =
      CGAL::make_mesh_3<Complex>(domain, criteria, params::no_perturb(), params::no_exude(), params::manifold());
  SurfaceMesh surface;
  CGAL::facets_in_complex_3_to_triangle_mesh(complex, surface);
  if (surface.is_empty() || !CGAL::is_closed(surface))
    throw std::runtime_error("meshing the implicit solid gave no closed surface");
  if (!PMP::is_outward_oriented(surface)) PMP::reverse_face_orientations(surface);
  return to_mesh(surface);
}

}  // namespace handrig
