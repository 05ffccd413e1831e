// Exact welding of seam copies.
#include <gtest/gtest.h>

#include "mesh/vertex_weld.h"

namespace handrig {
namespace {

TEST(VertexWeld, WeldsExactlyEqualPositionsOnly) {
  const std::vector<glm::dvec3> p{{0, 0, 0}, {1, 0, 0}, {-0.0, 0, 0}, {1, 0, 1e-300}, {1, 0, 0}};
  const VertexWeld w = weld_equal_positions(p);
  EXPECT_EQ(w.welded, (std::vector<int>{0, 1, 0, 2, 1}));
  EXPECT_EQ(w.first, (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(w.copies(), 2u);
}

TEST(VertexWeld, WeldedMeshRenumbersTrianglesAndSeamsClose) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.triangles = {{0, 1, 2}, {3, 5, 4}};
  const VertexWeld w = weld_equal_positions(m.positions);
  const Mesh welded = welded_mesh(m, w);
  EXPECT_EQ(welded.positions.size(), 4u);
  EXPECT_EQ(welded.triangles[1], (std::array<int, 3>{1, 3, 2}));
  std::vector<glm::dvec3> moved = m.positions;
  moved[3] = {7, 7, 7};
  moved[1] = {2, 3, 4};
  close_seams(w, moved);
  EXPECT_EQ(moved[3], (glm::dvec3{2, 3, 4}));
}

}  // namespace
}  // namespace handrig
