#pragma once
// Deterministic point sets and query points for tests and benchmarks, in arbitrary length units.
#include <cstdint>
#include <random>
#include <vector>

#include <glm/glm.hpp>

#include "dffd/control_set.h"

namespace handrig::testing {

/// n points uniform in the unit cube.
std::vector<glm::dvec3> uniform_points(std::size_t n, std::uint64_t seed);
/// n points in a few tight Gaussian clusters inside the unit cube, plus its 8 corners.
std::vector<glm::dvec3> clustered_points(std::size_t n, std::uint64_t seed);
/// A k x k x k grid of spacing 1/(k-1) with every point jittered by `jitter` of the spacing
/// (k = round(n^(1/3))).
std::vector<glm::dvec3> jittered_grid(std::size_t n, double jitter, std::uint64_t seed);
/// Rings of points on the surface of a tube of radius 0.2 along +y, as a rig lays them around a
/// finger: about n points in rings of up to 16 points across the tube, each with a point at its
/// centre (where the bone is), rings as far apart as the points along a ring, plus a point beyond
/// each end. Rings are near-planar and near-circular (jitter 1e-3 of the radius and the spacing), as
/// placed by hand; exact circles would make every pair of rings cospherical.
std::vector<glm::dvec3> tube_rings(std::size_t n, std::uint64_t seed);

/// n query points uniform in the box of `points`, shrunk by `margin` of its size.
std::vector<glm::dvec3> queries_in_box(const std::vector<glm::dvec3>& points, std::size_t n, double margin, std::uint64_t seed);

/// Control points for a mesh: as ControlPoint values of kind standard, weight 1.
std::vector<ControlPoint> as_controls(const std::vector<glm::dvec3>& points);

}  // namespace handrig::testing
