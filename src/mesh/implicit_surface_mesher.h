#pragma once
// Closed triangle meshes of implicit solids cut flat by a plane, through CGAL's Mesh_3 (surface
// meshing of an implicit domain, the cut's border protected as a sharp feature curve). CGAL stays
// inside implicit_surface_mesher.cpp.
#include <functional>

#include "mesh/mesh.h"

namespace handrig {

/// A solid given by a function negative inside, zero on its surface, positive outside, close to
/// a signed distance (gradient length about 1 near the surface), in mesh units.
using ImplicitFunction = std::function<double(const glm::dvec3&)>;

struct ImplicitMeshingOptions {
  /// A ball holding the solid: the function must be positive on its sphere.
  glm::dvec3 bound_center;
  double bound_radius = 1;
  /// Largest radius of the surface Delaunay balls (Mesh_3's facet_size), also the spacing of
  /// the vertices along the cut's border, mesh units: edges are about this long or shorter.
  double facet_size = 0.1;
  /// Largest distance from a triangle's circumcentre to the level set, mesh units.
  double approximation = 0.005;
  /// The solid keeps the side glm::dot(p, cut_normal) >= cut_offset of the cutting plane, closed by
  /// a flat cap whose border stays a sharp edge.
  glm::dvec3 cut_normal{0, 1, 0};
  double cut_offset = 0;
  /// A point of the plane inside the solid from which the cut's cross-section is star-shaped:
  /// its border is found along rays from it.
  glm::dvec3 cut_center;
  /// Seed of the random choices of meshing: same seed, same mesh.
  unsigned seed = 0;
};

/// Meshes the solid {f < 0} cut by the plane of `options`: a closed, consistently outward
/// oriented 2-manifold whose triangles have angles of at least about 30 degrees (Mesh_3's
/// facet_angle), except a few next to the cut's border. Deterministic: the same function and
/// options give the same mesh bit for bit. Throws std::invalid_argument on non-positive sizes, a
/// cut centre outside the solid or off the plane, or a function that is not positive on the
/// bounding sphere; std::runtime_error when CGAL produces no closed manifold surface.
Mesh mesh_implicit_solid(const ImplicitFunction& f, const ImplicitMeshingOptions& options);

}  // namespace handrig
