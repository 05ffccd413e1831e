// Midpoint subdivision: four similar children per triangle, orientation and vertices kept.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "hand_measures.h"
#include "mesh/mesh_queries.h"
#include "mesh/mesh_subdivision.h"
#include "mesh/primitives.h"

namespace handrig {
namespace {

TEST(MeshSubdivision, SplitsEveryTriangleInFourKeepingVerticesAndAngles) {
  const Mesh sphere = make_uv_sphere(1.0, 6, 8);
  const Mesh fine = subdivide_midpoint(sphere);
  std::size_t edges = 3 * sphere.face_count() / 2;
  ASSERT_EQ(fine.face_count(), 4 * sphere.face_count());
  ASSERT_EQ(fine.vertex_count(), sphere.vertex_count() + edges);
  for (std::size_t v = 0; v < sphere.vertex_count(); ++v) EXPECT_TRUE(fine.positions[v] == sphere.positions[v]);
  EXPECT_EQ(testing::closed_manifold_problem(fine), "");
  // Flat subdivision keeps the volume and every child's angles are its parent's.
  EXPECT_NEAR(enclosed_volume(fine), enclosed_volume(sphere), 1e-12);
  for (std::size_t t = 0; t < sphere.face_count(); ++t)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(testing::smallest_angle_deg(fine, 4 * t + c), testing::smallest_angle_deg(sphere, t), 1e-9);
}

TEST(MeshSubdivision, NewVerticesAreEdgeMidpointsInOrderOfFirstUse) {
  Mesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {2, 2, 0}};
  m.triangles = {{0, 1, 2}, {2, 1, 3}};
  const Mesh fine = subdivide_midpoint(m);
  ASSERT_EQ(fine.vertex_count(), 9u);
  EXPECT_TRUE(fine.positions[4] == (glm::dvec3{1, 0, 0}));  // 0-1
  EXPECT_TRUE(fine.positions[5] == (glm::dvec3{1, 1, 0}));  // 1-2, shared with the second triangle
  EXPECT_TRUE(fine.positions[6] == (glm::dvec3{0, 1, 0}));  // 2-0
  EXPECT_EQ(fine.triangles[0], (std::array<int, 3>{0, 4, 6}));
  EXPECT_EQ(fine.triangles[3], (std::array<int, 3>{4, 5, 6}));
  EXPECT_EQ(fine.triangles[4], (std::array<int, 3>{2, 5, 8}));  // 1-3 is 7, 3-2 is 8
}

TEST(MeshSubdivision, RejectsMissingVertices) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}};
  m.triangles = {{0, 1, 2}};
  EXPECT_THROW(subdivide_midpoint(m), std::invalid_argument);
}

}  // namespace
}  // namespace handrig
