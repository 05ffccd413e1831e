// Exact welding of seam copies.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <tuple>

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

TEST(VertexWeld, ManyRoundCoordinatesNumberedByFirstAppearance) {
  // Integer and half-integer coordinates (whose bits differ only high up), each place several
  // times in a shuffled order, against a numbering by first appearance through an ordered map.
  std::vector<glm::dvec3> p;
  for (int x = 0; x < 40; ++x)
    for (int y = 0; y < 40; ++y)
      for (int z = 0; z < 10; ++z) p.push_back(0.5 * glm::dvec3(x, y, z));
  const std::size_t places = p.size();
  for (std::size_t i = 0; i < places; i += 3) p.push_back(p[i]);
  std::shuffle(p.begin(), p.end(), std::mt19937(7));
  std::map<std::tuple<double, double, double>, int> number;
  std::vector<int> welded, first;
  for (std::size_t v = 0; v < p.size(); ++v) {
    const auto [it, added] = number.try_emplace({p[v].x, p[v].y, p[v].z}, static_cast<int>(first.size()));
    if (added) first.push_back(static_cast<int>(v));
    welded.push_back(it->second);
  }
  const VertexWeld w = weld_equal_positions(p);
  EXPECT_EQ(w.first.size(), places);
  EXPECT_EQ(w.welded, welded);
  EXPECT_EQ(w.first, first);
}

}  // namespace
}  // namespace handrig
