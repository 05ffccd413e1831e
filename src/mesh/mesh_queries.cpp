// CGAL's self-intersection test and point-in-solid query behind the CGAL-free mesh_queries.h.
#include "mesh/mesh_queries.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <boost/iterator/function_output_iterator.hpp>

#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "mesh/ray_parity_inside.h"

namespace handrig {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;

SurfaceMesh to_surface_mesh(const Mesh& mesh) {
  SurfaceMesh surface;
  surface.reserve(mesh.vertex_count(), 3 * mesh.face_count() / 2, mesh.face_count());
  for (const glm::dvec3& p : mesh.positions) surface.add_vertex({p.x, p.y, p.z});
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto& t = mesh.triangles[f];
    for (int v : t)
      if (v < 0 || static_cast<std::size_t>(v) >= mesh.vertex_count())
        throw std::invalid_argument("triangle " + std::to_string(f) + " refers to missing vertex " + std::to_string(v));
    if (surface.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]),
                         SurfaceMesh::Vertex_index(t[2])) == SurfaceMesh::null_face())
      throw std::invalid_argument("triangle " + std::to_string(f) + " makes the mesh non-manifold");
  }
  return surface;
}

}  // namespace

bool mesh_self_intersects(const Mesh& mesh) {
  return CGAL::Polygon_mesh_processing::does_self_intersect(to_surface_mesh(mesh));
}

std::size_t self_intersecting_pairs(const Mesh& mesh) {
  std::size_t count = 0;
  CGAL::Polygon_mesh_processing::self_intersections(
      to_surface_mesh(mesh), boost::make_function_output_iterator([&count](const auto&) { ++count; }));
  return count;
}

double enclosed_volume(const Mesh& mesh) { return enclosed_volume(mesh, mesh.positions); }

double enclosed_volume(const Mesh& mesh, std::span<const glm::dvec3> positions) {
  double six_volume = 0;
  for (const auto& t : mesh.triangles) six_volume += glm::dot(positions[t[0]], glm::cross(positions[t[1]], positions[t[2]]));
  return six_volume / 6;
}

/// A closed, consistently oriented mesh is asked by ray parity (ray_parity_inside.h), whose answer
/// is the exact one, as CGAL's is; CGAL's AABB tree (built at the first point the rays along the
/// three axes cannot decide) answers the rest, and every point of an open mesh, where parity
/// depends on the ray and CGAL's own choice of rays is kept.
struct MeshInsideTest::Impl {
  struct Cgal {
    SurfaceMesh surface;
    CGAL::Side_of_triangle_mesh<SurfaceMesh, K> side;
    explicit Cgal(const Mesh& mesh) : surface(to_surface_mesh(mesh)), side(surface) {}
  };
  Mesh mesh;
  std::optional<mesh_detail::RayParityInside> parity;
  mutable std::once_flag once;
  mutable std::unique_ptr<Cgal> cgal;

  explicit Impl(const Mesh& m) {
    for (std::size_t f = 0; f < m.face_count(); ++f)
      for (int v : m.triangles[f])
        if (v < 0 || static_cast<std::size_t>(v) >= m.vertex_count())
          throw std::invalid_argument("triangle " + std::to_string(f) + " refers to missing vertex " + std::to_string(v));
    if (mesh_detail::is_closed_oriented(m.vertex_count(), m.triangles)) {
      mesh.positions = m.positions;
      mesh.triangles = m.triangles;
      parity.emplace(mesh.positions, mesh.triangles);
    } else {
      cgal = std::make_unique<Cgal>(m);
    }
  }
  const Cgal& cgal_test() const {
    std::call_once(once, [&] {
      if (!cgal) cgal = std::make_unique<Cgal>(mesh);
    });
    return *cgal;
  }
};

MeshInsideTest::MeshInsideTest(const Mesh& mesh) : impl_(std::make_unique<Impl>(mesh)) {}
MeshInsideTest::~MeshInsideTest() = default;

bool MeshInsideTest::contains(const glm::dvec3& p) const {
  if (impl_->parity)
    if (const std::optional<bool> inside = impl_->parity->contains(p)) return *inside;
  return impl_->cgal_test().side(K::Point_3(p.x, p.y, p.z)) == CGAL::ON_BOUNDED_SIDE;
}

bool point_inside_mesh(const Mesh& mesh, const glm::dvec3& p) { return MeshInsideTest(mesh).contains(p); }

}  // namespace handrig
