// Ray picking on a triangle mesh with CGAL's AABB tree over the non-degenerate triangles. The
// tree finds the triangle; the hit's distance and barycentric coordinates are then computed on it
// in double precision (Moller-Trumbore, falling back to the CGAL point when the ray grazes).
#include "view/surface_picker.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace handrig::view {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Traits = CGAL::AABB_traits<Kernel, Primitive>;
using AabbTree = CGAL::AABB_tree<Traits>;

Point to_point(const Vec3& v) { return {v.x, v.y, v.z}; }
Vec3 to_vec(const Point& p) { return {p.x(), p.y(), p.z()}; }

/// Barycentric coordinates of `p` (assumed in the plane) in triangle a, b, c, clamped into the
/// triangle and renormalised.
std::array<double, 3> barycentric_of(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e0 = b - a, e1 = c - a, q = p - a;
  const double d00 = dot(e0, e0), d01 = dot(e0, e1), d11 = dot(e1, e1);
  const double d20 = dot(q, e0), d21 = dot(q, e1), den = d00 * d11 - d01 * d01;
  double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  double u = 1 - v - w;
  u = std::max(u, 0.0), v = std::max(v, 0.0), w = std::max(w, 0.0);
  const double s = u + v + w;
  return {u / s, v / s, w / s};
}

}  // namespace

struct SurfacePicker::Tree {
  std::vector<std::array<int, 3>> triangles;  ///< all F triangles, as given
  std::size_t vertex_count = 0;
  std::vector<Vec3> positions;
  std::vector<Triangle> soup;    ///< the non-degenerate triangles, in the tree
  std::vector<int> soup_to_face;  ///< soup index -> triangle index
  AabbTree tree;

  void rebuild() {
    soup.clear();
    soup_to_face.clear();
    for (std::size_t f = 0; f < triangles.size(); ++f) {
      const auto& t = triangles[f];
      Triangle tri(to_point(positions[t[0]]), to_point(positions[t[1]]), to_point(positions[t[2]]));
      if (tri.is_degenerate()) continue;
      soup.push_back(tri);
      soup_to_face.push_back(static_cast<int>(f));
    }
    tree.clear();
    tree.insert(soup.cbegin(), soup.cend());
    tree.build();
  }
};

SurfacePicker::SurfacePicker(std::span<const Vec3> positions, std::span<const std::array<int, 3>> triangles)
    : tree_(std::make_unique<Tree>()) {
  const auto n = static_cast<long long>(positions.size());
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (int k : triangles[f])
      if (k < 0 || k >= n)
        throw std::invalid_argument("SurfacePicker: triangle " + std::to_string(f) + " has vertex " +
                                    std::to_string(k) + ", outside [0, " + std::to_string(n) + ")");
  tree_->triangles.assign(triangles.begin(), triangles.end());
  tree_->vertex_count = positions.size();
  tree_->positions.assign(positions.begin(), positions.end());
  tree_->rebuild();
}

SurfacePicker::SurfacePicker(const Mesh& mesh) : SurfacePicker(mesh.positions, mesh.triangles) {}

SurfacePicker::~SurfacePicker() = default;
SurfacePicker::SurfacePicker(SurfacePicker&&) noexcept = default;
SurfacePicker& SurfacePicker::operator=(SurfacePicker&&) noexcept = default;

void SurfacePicker::update_positions(std::span<const Vec3> positions) {
  if (positions.size() != tree_->vertex_count)
    throw std::invalid_argument("SurfacePicker::update_positions: " + std::to_string(positions.size()) +
                                " positions for a mesh of " + std::to_string(tree_->vertex_count) + " vertices");
  tree_->positions.assign(positions.begin(), positions.end());
  tree_->rebuild();
}

std::size_t SurfacePicker::vertex_count() const { return tree_->vertex_count; }
std::size_t SurfacePicker::triangle_count() const { return tree_->triangles.size(); }

std::optional<SurfaceHit> SurfacePicker::first_hit(const Ray& ray) const {
  if (tree_->soup.empty() || !is_finite(ray.origin) || !is_finite(ray.direction) || norm(ray.direction) == 0)
    return std::nullopt;
  const Kernel::Ray_3 cgal_ray(to_point(ray.origin), Kernel::Vector_3(ray.direction.x, ray.direction.y, ray.direction.z));
  const auto found = tree_->tree.first_intersection(cgal_ray);
  if (!found) return std::nullopt;

  const int soup_index = static_cast<int>(found->second - tree_->soup.cbegin());
  const int face = tree_->soup_to_face[soup_index];
  const auto& t = tree_->triangles[face];
  const Vec3 a = tree_->positions[t[0]], b = tree_->positions[t[1]], c = tree_->positions[t[2]];

  Vec3 point;
  if (const Point* p = boost::get<Point>(&found->first)) {
    point = to_vec(*p);
  } else {
    // The ray lies in the triangle's plane: CGAL gives a segment; its end nearer the origin.
    const auto& s = boost::get<Kernel::Segment_3>(found->first);
    const Vec3 p0 = to_vec(s.source()), p1 = to_vec(s.target());
    point = distance(p0, ray.origin) <= distance(p1, ray.origin) ? p0 : p1;
  }

  SurfaceHit hit;
  hit.triangle = face;
  const Vec3 d = ray.direction / norm(ray.direction);
  const Vec3 e1 = b - a, e2 = c - a, pv = cross(d, e2);
  const double det = dot(e1, pv);
  const double scale = norm(e1) * norm(e2);
  if (std::abs(det) > 1e-12 * scale) {
    const Vec3 tv = ray.origin - a, qv = cross(tv, e1);
    double v = dot(tv, pv) / det, w = dot(d, qv) / det;
    v = std::clamp(v, 0.0, 1.0), w = std::clamp(w, 0.0, 1.0 - v);
    hit.barycentric = {1 - v - w, v, w};
    hit.distance = std::max(dot(e2, qv) / det, 0.0);
    hit.point = a * hit.barycentric[0] + b * hit.barycentric[1] + c * hit.barycentric[2];
  } else {
    hit.barycentric = barycentric_of(point, a, b, c);
    hit.point = point;
    hit.distance = distance(point, ray.origin);
  }
  return hit;
}

std::optional<SurfaceHit> pick_surface(const Ray& ray, std::span<const Vec3> positions,
                                       std::span<const std::array<int, 3>> triangles) {
  return SurfacePicker(positions, triangles).first_hit(ray);
}

}  // namespace handrig::view
