// Closed meshes of revolution around the Y axis: a stack of circles between two poles (sphere,
// capsule), and the torus.
#include "mesh/primitives.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace handrig {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Circle {
  double radius, y;
};

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

/// Bottom pole, the circles from bottom to top (vertex j of each at angle 2 pi j / segments from
/// +X towards +Z), top pole; fans at the poles and quads split in two between circles, all
/// counter-clockwise seen from outside.
Mesh revolve(double bottom_y, const std::vector<Circle>& circles, double top_y, int segments) {
  Mesh mesh;
  const int n = static_cast<int>(circles.size());
  mesh.positions.reserve(2 + static_cast<std::size_t>(n) * segments);
  mesh.positions.push_back({0, bottom_y, 0});
  for (const Circle& c : circles)
    for (int j = 0; j < segments; ++j) {
      const double angle = 2 * kPi * j / segments;
      mesh.positions.push_back({c.radius * std::cos(angle), c.y, c.radius * std::sin(angle)});
    }
  const int top = 1 + n * segments;
  mesh.positions.push_back({0, top_y, 0});

  const auto at = [segments](int circle, int j) { return 1 + circle * segments + j % segments; };
  mesh.triangles.reserve(2 * static_cast<std::size_t>(n) * segments);
  for (int j = 0; j < segments; ++j) mesh.triangles.push_back({0, at(0, j), at(0, j + 1)});
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j < segments; ++j) {
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
    }
  for (int j = 0; j < segments; ++j) mesh.triangles.push_back({top, at(n - 1, j + 1), at(n - 1, j)});
  return mesh;
}

}  // namespace

Mesh make_uv_sphere(double radius, int rings, int segments) {
  require(radius > 0 && std::isfinite(radius), "make_uv_sphere: radius must be positive and finite");
  require(rings >= 2 && segments >= 3, "make_uv_sphere: needs rings >= 2 and segments >= 3");
  std::vector<Circle> circles;
  for (int i = 1; i < rings; ++i) {
    const double polar = kPi * i / rings;
    circles.push_back({radius * std::sin(polar), -radius * std::cos(polar)});
  }
  return revolve(-radius, circles, radius, segments);
}

Mesh make_capsule(double radius, double length, int rings_per_cap, int rings_along, int segments) {
  require(radius > 0 && std::isfinite(radius), "make_capsule: radius must be positive and finite");
  require(length > 0 && std::isfinite(length), "make_capsule: length must be positive and finite");
  require(rings_per_cap >= 1 && rings_along >= 1 && segments >= 3,
          "make_capsule: needs rings_per_cap >= 1, rings_along >= 1 and segments >= 3");
  std::vector<Circle> circles;
  const auto cap_circle = [&](int k) {  // k-th circle from a pole, 0 < k < rings_per_cap
    const double polar = 0.5 * kPi * k / rings_per_cap;
    return Circle{radius * std::sin(polar), radius * std::cos(polar)};
  };
  for (int k = 1; k < rings_per_cap; ++k) circles.push_back({cap_circle(k).radius, -cap_circle(k).y});
  for (int m = 0; m <= rings_along; ++m) circles.push_back({radius, length * m / rings_along});
  for (int k = rings_per_cap - 1; k >= 1; --k) circles.push_back({cap_circle(k).radius, length + cap_circle(k).y});
  return revolve(-radius, circles, length + radius, segments);
}

Mesh make_torus(double major_radius, double minor_radius, int rings, int segments) {
  require(minor_radius > 0 && major_radius > minor_radius && std::isfinite(major_radius),
          "make_torus: needs 0 < minor_radius < major_radius, finite");
  require(rings >= 3 && segments >= 3, "make_torus: needs rings >= 3 and segments >= 3");
  Mesh mesh;
  mesh.positions.reserve(static_cast<std::size_t>(rings) * segments);
  for (int i = 0; i < rings; ++i) {
    const double around = 2 * kPi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double tube = 2 * kPi * j / segments;
      const double r = major_radius + minor_radius * std::cos(tube);
      mesh.positions.push_back({r * std::cos(around), minor_radius * std::sin(tube), r * std::sin(around)});
    }
  }
  const auto at = [rings, segments](int i, int j) { return (i % rings) * segments + j % segments; };
  mesh.triangles.reserve(2 * static_cast<std::size_t>(rings) * segments);
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      mesh.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  return mesh;
}

}  // namespace handrig
