#include "mesh/hand_skin.h"

#include <cmath>
#include <vector>

#include "mesh/implicit_surface_mesher.h"

namespace handrig::hand_detail {
namespace {

/// Newton's method for shape(p) = 0 along the gradient, restricted to the plane y = const when
/// `in_plane`.
glm::dvec3 project(const HandShape& shape, glm::dvec3 p, bool in_plane) {
  for (int i = 0; i < 10; ++i) {
    const double f = shape(p);
    if (std::abs(f) < 1e-10) break;
    glm::dvec3 g = shape.gradient(p);
    if (in_plane) g.y = 0;
    const double g2 = glm::dot(g, g);
    if (!(g2 > 1e-12)) break;
    p -= g * (f / g2);
  }
  return p;
}

}  // namespace

Mesh mesh_hand_skin(const HandShape& shape, double edge_length) {
  ImplicitMeshingOptions options;
  options.bound_center = shape.bound_center();
  options.bound_radius = shape.bound_radius();
  options.facet_size = edge_length;
  options.approximation = edge_length / 20;
  options.cut_normal = {0, 1, 0};
  options.cut_offset = 0;
  options.cut_center = {0, 0, 0};
  Mesh mesh = mesh_implicit_solid([&shape](const glm::dvec3& p) { return shape(p); }, options);
  snap_to_skin(mesh, shape);
  return mesh;
}

void snap_to_skin(Mesh& mesh, const HandShape& shape) {
  constexpr double on_cut = 1e-4;
  std::vector<char> cut(mesh.vertex_count()), border(mesh.vertex_count());
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    cut[v] = std::abs(mesh.positions[v].y) <= on_cut;
    if (cut[v]) mesh.positions[v].y = 0;
  }
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (cut[t[k]] && (!cut[t[(k + 1) % 3]] || !cut[t[(k + 2) % 3]])) border[t[k]] = 1;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    if (!cut[v] || border[v]) mesh.positions[v] = project(shape, mesh.positions[v], border[v]);
}

}  // namespace handrig::hand_detail
