// Ray picking on a triangle mesh with CGAL's AABB tree over the non-degenerate triangles. The
// tree's kernel has exact predicates, so a ray through a vertex or along a shared edge still hits
// one of the triangles there (with plain doubles about 5% of such rays slipped through). The tree
// lists the triangles the ray crosses; the distances to their planes, in doubles, choose the first.
#include "view/surface_picker.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>

#include "dffd/finite.h"

namespace handrig::view {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Traits = CGAL::AABB_traits<Kernel, Primitive>;
using AabbTree = CGAL::AABB_tree<Traits>;

Point to_point(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
glm::dvec3 to_vec(const Point& p) { return {p.x(), p.y(), p.z()}; }

/// Barycentric coordinates of `p` (assumed in the plane) in triangle a, b, c, clamped into the
/// triangle and renormalised.
std::array<double, 3> barycentric_of(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e0 = b - a, e1 = c - a, q = p - a;
  const double d00 = glm::dot(e0, e0), d01 = glm::dot(e0, e1), d11 = glm::dot(e1, e1);
  const double d20 = glm::dot(q, e0), d21 = glm::dot(q, e1), den = d00 * d11 - d01 * d01;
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
  std::vector<glm::dvec3> positions;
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

SurfacePicker::SurfacePicker(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles)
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

void SurfacePicker::update_positions(std::span<const glm::dvec3> positions) {
  if (positions.size() != tree_->vertex_count)
    throw std::invalid_argument("SurfacePicker::update_positions: " + std::to_string(positions.size()) +
                                " positions for a mesh of " + std::to_string(tree_->vertex_count) + " vertices");
  tree_->positions.assign(positions.begin(), positions.end());
  tree_->rebuild();
}

std::size_t SurfacePicker::vertex_count() const { return tree_->vertex_count; }
std::size_t SurfacePicker::triangle_count() const { return tree_->triangles.size(); }

std::optional<SurfaceHit> SurfacePicker::first_hit(const Ray& ray) const {
  if (tree_->soup.empty() || !is_finite(ray.origin) || !is_finite(ray.direction) || glm::length(ray.direction) == 0)
    return std::nullopt;
  const glm::dvec3 d = glm::normalize(ray.direction);
  const Kernel::Ray_3 cgal_ray(to_point(ray.origin), Kernel::Vector_3(d.x, d.y, d.z));
  // Every triangle the ray meets, by exact predicates; the tree's first_intersection would build
  // each hit point in doubles and can lose the one at a shared vertex.
  std::vector<TriangleIterator> crossed;
  tree_->tree.all_intersected_primitives(cgal_ray, std::back_inserter(crossed));

  std::optional<SurfaceHit> best;
  for (const TriangleIterator it : crossed) {
    const int face = tree_->soup_to_face[it - tree_->soup.cbegin()];
    const auto& t = tree_->triangles[face];
    const glm::dvec3 a = tree_->positions[t[0]], b = tree_->positions[t[1]], c = tree_->positions[t[2]];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double facing = glm::dot(n, d);
    double along;
    if (std::abs(facing) > 1e-12 * glm::length(n)) {
      along = std::max(glm::dot(n, a - ray.origin) / facing, 0.0);
    } else {
      // The ray lies in the triangle's plane: it enters at the nearer end of the shared segment.
      along = std::numeric_limits<double>::infinity();
      if (const auto cut = CGAL::intersection(cgal_ray, *it)) {
        if (const Point* p = boost::get<Point>(&*cut)) {
          along = glm::dot(to_vec(*p) - ray.origin, d);
        } else if (const auto* s = boost::get<Kernel::Segment_3>(&*cut)) {
          along = std::min(glm::dot(to_vec(s->source()) - ray.origin, d), glm::dot(to_vec(s->target()) - ray.origin, d));
        }
      }
      along = std::max(along, 0.0);
    }
    if (best && best->distance <= along) continue;
    SurfaceHit hit;
    hit.triangle = face;
    hit.barycentric = barycentric_of(ray.origin + d * along, a, b, c);
    hit.point = a * hit.barycentric[0] + b * hit.barycentric[1] + c * hit.barycentric[2];
    hit.distance = along;
    best = hit;
  }
  return best;
}

std::optional<SurfaceHit> pick_surface(const Ray& ray, std::span<const glm::dvec3> positions,
                                       std::span<const std::array<int, 3>> triangles) {
  return SurfacePicker(positions, triangles).first_hit(ray);
}

}  // namespace handrig::view
