// Self-intersection, point-in-solid and volume queries on closed meshes.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/mesh_queries.h"
#include "mesh/primitives.h"

namespace handrig {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Two meshes as one, the second moved by `offset`.
Mesh merged(const Mesh& a, const Mesh& b, const glm::dvec3& offset) {
  Mesh m = a;
  const int base = static_cast<int>(a.vertex_count());
  for (const glm::dvec3& p : b.positions) m.positions.push_back(p + offset);
  for (const auto& t : b.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return m;
}

TEST(MeshQueries, EnclosedVolumeIsSignedByOrientation) {
  const Mesh torus = make_torus(2.0, 0.5, 96, 48);
  const double exact = 2 * kPi * kPi * 2.0 * 0.25;
  EXPECT_NEAR(enclosed_volume(torus), exact, 0.01 * exact);
  Mesh inverted = torus;
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(enclosed_volume(inverted), -enclosed_volume(torus), 1e-9);
}

TEST(MeshQueries, SelfIntersectionOfOverlappingAndSeparateParts) {
  const Mesh sphere = make_uv_sphere(1.0, 12, 16);
  EXPECT_FALSE(mesh_self_intersects(sphere));
  EXPECT_FALSE(mesh_self_intersects(merged(sphere, sphere, {3, 0, 0})));
  EXPECT_TRUE(mesh_self_intersects(merged(sphere, sphere, {1, 0.1, 0.05})));
  EXPECT_EQ(self_intersecting_pairs(merged(sphere, sphere, {3, 0, 0})), 0u);
  EXPECT_GT(self_intersecting_pairs(merged(sphere, sphere, {1, 0.1, 0.05})), 0u);
}

TEST(MeshQueries, PointsInsideATorus) {
  const Mesh torus = make_torus(2.0, 0.5, 48, 24);
  const MeshInsideTest inside(torus);
  EXPECT_TRUE(inside.contains({2, 0, 0}));
  EXPECT_TRUE(inside.contains({0, 0.2, -2.2}));
  EXPECT_FALSE(inside.contains({0, 0, 0}));  // the hole
  EXPECT_FALSE(inside.contains({2, 0.6, 0}));
  EXPECT_FALSE(inside.contains({5, 0, 0}));
  EXPECT_TRUE(point_inside_mesh(torus, {-2, 0, 0}));
}

TEST(MeshQueries, RejectMissingVertices) {
  Mesh m = make_uv_sphere(1.0, 4, 6);
  m.triangles[0][0] = 1000;
  EXPECT_THROW(mesh_self_intersects(m), std::invalid_argument);
  EXPECT_THROW(MeshInsideTest{m}, std::invalid_argument);
}

}  // namespace
}  // namespace handrig
