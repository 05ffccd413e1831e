// Primitives are closed, consistently outward-oriented 2-manifolds of the documented size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

#include "mesh/primitives.h"

namespace handrig {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Every directed edge is used exactly once and its reverse exactly once: each edge is shared by
/// exactly two triangles, with opposite orientation.
::testing::AssertionResult closed_manifold(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    if (count != 1)
      return ::testing::AssertionFailure()
             << "edge " << edge.first << "-" << edge.second << " used " << count << " times";
    if (!directed.count({edge.second, edge.first}))
      return ::testing::AssertionFailure() << "edge " << edge.first << "-" << edge.second << " has no opposite";
  }
  for (const auto& t : mesh.triangles)
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return ::testing::AssertionFailure() << "degenerate triangle";
  return ::testing::AssertionSuccess();
}

int euler_characteristic(const Mesh& mesh) {
  std::set<std::pair<int, int>> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  return static_cast<int>(mesh.vertex_count()) - static_cast<int>(edges.size()) + static_cast<int>(mesh.face_count());
}

double signed_volume(const Mesh& mesh) {
  double six_v = 0;
  for (const auto& t : mesh.triangles)
    six_v += glm::dot(mesh.positions[t[0]], glm::cross(mesh.positions[t[1]], mesh.positions[t[2]]));
  return six_v / 6;
}

bool all_vertices_distinct(const Mesh& mesh) {
  std::vector<std::array<double, 3>> p;
  for (const glm::dvec3& v : mesh.positions) p.push_back({v.x, v.y, v.z});
  std::sort(p.begin(), p.end());
  return std::adjacent_find(p.begin(), p.end()) == p.end();
}

bool all_vertices_used(const Mesh& mesh) {
  std::vector<bool> used(mesh.vertex_count());
  for (const auto& t : mesh.triangles)
    for (int v : t) used[v] = true;
  return std::all_of(used.begin(), used.end(), [](bool u) { return u; });
}

/// Smallest interior angle over all triangles, degrees.
double min_angle_degrees(const Mesh& mesh) {
  double smallest = 180;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 a = mesh.positions[t[(k + 1) % 3]] - mesh.positions[t[k]];
      const glm::dvec3 b = mesh.positions[t[(k + 2) % 3]] - mesh.positions[t[k]];
      smallest = std::min(smallest, std::acos(glm::dot(a, b) / (glm::length(a) * glm::length(b))) * 180 / kPi);
    }
  return smallest;
}

/// Each triangle's normal points away from the nearest point of `axis_point(centroid)`.
template <class AxisPoint>
bool faces_point_outward(const Mesh& mesh, AxisPoint axis_point) {
  for (const auto& t : mesh.triangles) {
    const glm::dvec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    const glm::dvec3 centroid = (a + b + c) * (1.0 / 3);
    if (glm::dot(glm::cross(b - a, c - a), centroid - axis_point(centroid)) <= 0) return false;
  }
  return true;
}

void expect_identical(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(UvSphere, IsAClosedManifoldOfTheDocumentedSize) {
  const int rings = 12, segments = 20;
  const Mesh m = make_uv_sphere(2.0, rings, segments);
  EXPECT_EQ(m.vertex_count(), static_cast<std::size_t>(2 + (rings - 1) * segments));
  EXPECT_EQ(m.face_count(), static_cast<std::size_t>(2 * (rings - 1) * segments));
  EXPECT_TRUE(closed_manifold(m));
  EXPECT_EQ(euler_characteristic(m), 2);
  EXPECT_TRUE(all_vertices_distinct(m));
  EXPECT_TRUE(all_vertices_used(m));
  EXPECT_TRUE(m.uvs.empty() && m.normals.empty());
  EXPECT_EQ(m.positions.front(), (glm::dvec3{0, -2, 0}));
  EXPECT_EQ(m.positions.back(), (glm::dvec3{0, 2, 0}));
  for (const glm::dvec3& p : m.positions) EXPECT_NEAR(glm::length(p), 2.0, 1e-12);
}

TEST(UvSphere, IsOrientedOutwardWithTheAnalyticVolume) {
  const Mesh m = make_uv_sphere(1.5, 48, 96);
  EXPECT_TRUE(faces_point_outward(m, [](const glm::dvec3&) { return glm::dvec3{}; }));
  const double exact = 4.0 / 3.0 * kPi * std::pow(1.5, 3);
  EXPECT_GT(signed_volume(m), 0);
  EXPECT_NEAR(signed_volume(m) / exact, 1.0, 3e-3);
  EXPECT_LT(signed_volume(m), exact);  // inscribed polyhedron
}

TEST(UvSphere, SmallestCaseIsAClosedBipyramid) {
  const Mesh m = make_uv_sphere(1, 2, 3);
  EXPECT_EQ(m.vertex_count(), 5u);
  EXPECT_EQ(m.face_count(), 6u);
  EXPECT_TRUE(closed_manifold(m));
  EXPECT_GT(signed_volume(m), 0);
}

TEST(Capsule, IsAClosedManifoldOfTheDocumentedSize) {
  const int per_cap = 6, along = 10, segments = 24;
  const double radius = 0.5, length = 3.0;
  const Mesh m = make_capsule(radius, length, per_cap, along, segments);
  EXPECT_EQ(m.vertex_count(), static_cast<std::size_t>(2 + (2 * per_cap + along - 1) * segments));
  EXPECT_EQ(m.face_count(), 2 * (m.vertex_count() - 2));
  EXPECT_TRUE(closed_manifold(m));
  EXPECT_EQ(euler_characteristic(m), 2);
  EXPECT_TRUE(all_vertices_distinct(m));
  EXPECT_TRUE(all_vertices_used(m));
  EXPECT_EQ(m.positions.front(), (glm::dvec3{0, -radius, 0}));
  EXPECT_EQ(m.positions.back(), (glm::dvec3{0, length + radius, 0}));
  // Every vertex lies at `radius` from the axis segment.
  for (const glm::dvec3& p : m.positions) {
    const glm::dvec3 nearest{0, std::clamp(p.y, 0.0, length), 0};
    EXPECT_NEAR(glm::distance(p, nearest), radius, 1e-12);
  }
}

TEST(Capsule, IsOrientedOutwardWithTheAnalyticVolume) {
  const double radius = 0.8, length = 5.0;
  const Mesh m = make_capsule(radius, length, 16, 20, 96);
  EXPECT_TRUE(closed_manifold(m));
  EXPECT_TRUE(faces_point_outward(m, [&](const glm::dvec3& c) { return glm::dvec3{0, std::clamp(c.y, 0.0, length), 0}; }));
  const double exact = kPi * radius * radius * length + 4.0 / 3.0 * kPi * std::pow(radius, 3);
  EXPECT_GT(signed_volume(m), 0);
  EXPECT_NEAR(signed_volume(m) / exact, 1.0, 3e-3);
}

TEST(Capsule, HasReasonableTriangles) {
  // A finger-like capsule: cylinder bands about as tall as a sector is wide.
  const Mesh m = make_capsule(1.0, 6.0, 6, 16, 24);
  EXPECT_GT(min_angle_degrees(m), 10.0);
}

TEST(Capsule, OneRingCapsAndOneBandStillClose) {
  const Mesh m = make_capsule(1, 1, 1, 1, 3);
  EXPECT_EQ(m.vertex_count(), 8u);
  EXPECT_TRUE(closed_manifold(m));
  EXPECT_GT(signed_volume(m), 0);
}

TEST(Torus, IsAClosedManifoldOfGenusOne) {
  const int rings = 24, segments = 12;
  const Mesh m = make_torus(2.0, 0.5, rings, segments);
  EXPECT_EQ(m.vertex_count(), static_cast<std::size_t>(rings * segments));
  EXPECT_EQ(m.face_count(), static_cast<std::size_t>(2 * rings * segments));
  EXPECT_TRUE(closed_manifold(m));
  EXPECT_EQ(euler_characteristic(m), 0);
  EXPECT_TRUE(all_vertices_distinct(m));
}

TEST(Torus, IsOrientedOutwardWithTheAnalyticVolume) {
  const double major = 2.0, minor = 0.6;
  const Mesh m = make_torus(major, minor, 128, 64);
  const auto tube_centre = [&](const glm::dvec3& c) {
    const double r = std::hypot(c.x, c.z);
    return glm::dvec3{c.x / r * major, 0, c.z / r * major};
  };
  EXPECT_TRUE(faces_point_outward(m, tube_centre));
  const double exact = 2 * kPi * kPi * major * minor * minor;
  EXPECT_GT(signed_volume(m), 0);
  EXPECT_NEAR(signed_volume(m) / exact, 1.0, 3e-3);
}

TEST(Primitives, AreDeterministic) {
  expect_identical(make_uv_sphere(1.25, 9, 17), make_uv_sphere(1.25, 9, 17));
  expect_identical(make_capsule(0.3, 2, 4, 7, 15), make_capsule(0.3, 2, 4, 7, 15));
  expect_identical(make_torus(3, 1, 11, 7), make_torus(3, 1, 11, 7));
}

TEST(Primitives, RejectInvalidArguments) {
  EXPECT_THROW(make_uv_sphere(0, 8, 8), std::invalid_argument);
  EXPECT_THROW(make_uv_sphere(1, 1, 8), std::invalid_argument);
  EXPECT_THROW(make_uv_sphere(1, 8, 2), std::invalid_argument);
  EXPECT_THROW(make_uv_sphere(NAN, 8, 8), std::invalid_argument);
  EXPECT_THROW(make_capsule(1, 0, 2, 2, 8), std::invalid_argument);
  EXPECT_THROW(make_capsule(-1, 1, 2, 2, 8), std::invalid_argument);
  EXPECT_THROW(make_capsule(1, 1, 0, 2, 8), std::invalid_argument);
  EXPECT_THROW(make_capsule(1, 1, 2, 0, 8), std::invalid_argument);
  EXPECT_THROW(make_capsule(1, 1, 2, 2, 2), std::invalid_argument);
  EXPECT_THROW(make_torus(1, 1, 8, 8), std::invalid_argument);
  EXPECT_THROW(make_torus(2, 1, 2, 8), std::invalid_argument);
}

}  // namespace
}  // namespace handrig
