#pragma once
// Measurements of triangle meshes for the hand's tests, computed directly from the triangles
// (brute force, no acceleration): cross-sections by a plane, ray hits, triangle angles, the
// topology of vertex links. Lengths in mesh units.
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace handrig::testing {

/// The closed curves where the plane {p : p[axis] = value} (axis 0, 1, 2 for x, y, z) cuts the
/// mesh, each as the points where it crosses the mesh's edges (unordered). Vertices exactly on
/// the plane count as above it.
std::vector<std::vector<glm::dvec3>> cross_section_loops(const Mesh& mesh, int axis, double value);

/// Distance along the unit `direction` from `origin` to the nearest triangle the ray hits.
std::optional<double> ray_hit(const Mesh& mesh, const glm::dvec3& origin, const glm::dvec3& direction);

/// The smallest interior angle of triangle t, degrees.
double smallest_angle_deg(const Mesh& mesh, std::size_t t);

/// "" when every edge is used by exactly two triangles with opposite orientations, no triangle
/// repeats a vertex, and the triangles around every vertex form a single fan closed into a disk;
/// otherwise what is wrong.
std::string closed_manifold_problem(const Mesh& mesh);

/// V - E + F.
int euler_characteristic(const Mesh& mesh);

/// p turned by `degrees` about the line through `center` along the unit `axis` (right-hand rule).
glm::dvec3 rotate_about(const glm::dvec3& p, const glm::dvec3& center, const glm::dvec3& axis, double degrees);

}  // namespace handrig::testing
