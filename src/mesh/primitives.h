#pragma once
// Deterministic closed triangle meshes for tests and benchmarks. Every mesh is a closed,
// consistently oriented 2-manifold: triangles counter-clockwise seen from outside, no duplicated
// vertices, no uvs or normals. Lengths are in mesh units; the same arguments give the same mesh,
// bit for bit. Invalid arguments (non-positive sizes, too few rings or segments) throw
// std::invalid_argument: they are programming errors, not user input.
#include "mesh/mesh.h"

namespace handrig {

/// Sphere of `radius` centred at the origin, poles on the Y axis. `rings` >= 2 latitude bands
/// (equal angles) and `segments` >= 3 longitude sectors. Vertex 0 is the bottom pole (0,-r,0),
/// then rings-1 circles of `segments` vertices from bottom to top, then the top pole (0,r,0):
/// 2 + (rings-1) * segments vertices, 2 * (rings-1) * segments triangles.
Mesh make_uv_sphere(double radius, int rings, int segments);

/// Capsule ("finger"): all points at distance `radius` from the axis segment (0,0,0)-(0,length,0),
/// so it spans y in [-radius, length + radius]. Each hemispherical cap has `rings_per_cap` >= 1
/// latitude bands from pole to equator, the cylinder `rings_along` >= 1 bands of equal height,
/// every circle has `segments` >= 3 vertices. Vertex 0 is the bottom pole, then the circles from
/// bottom to top, then the top pole: 2 + (2 * rings_per_cap + rings_along - 1) * segments vertices.
/// Volume pi r^2 length + 4/3 pi r^3.
Mesh make_capsule(double radius, double length, int rings_per_cap, int rings_along, int segments);

/// Torus around the Y axis, centred at the origin: tube of radius `minor_radius` < `major_radius`
/// whose centre circle has radius `major_radius` in the XZ plane. `rings` >= 3 circles around the
/// Y axis, each a cross-section of `segments` >= 3 vertices: rings * segments vertices, twice as
/// many triangles. Volume 2 pi^2 R r^2.
Mesh make_torus(double major_radius, double minor_radius, int rings, int segments);

}  // namespace handrig
