// NaturalNeighborSets (the repair pass's natural neighbours from the triangulation alone) against
// the Deformer's frozen Sibson rows: the same nodes, for every vertex, on random points in a box
// with the box cage, and empty outside the hull when the cage is off.
#include <gtest/gtest.h>

#include <random>

#include "dffd/deformer.h"
#include "rig/natural_neighbor_sets.h"

namespace handrig {
namespace {

TEST(NaturalNeighborSets, AreTheNodesOfTheFrozenRowsWithPositiveCoordinates) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<ControlPoint> controls;
  for (int k = 0; k < 300; ++k) controls.push_back({{u(rng), u(rng), u(rng)}});
  std::vector<glm::dvec3> vertices;
  for (int k = 0; k < 3000; ++k) vertices.push_back({1.2 * u(rng), 1.2 * u(rng), 1.2 * u(rng)});
  const Deformer deformer(vertices, controls);
  std::vector<glm::dvec3> nodes(deformer.nodes().begin(), deformer.nodes().end());
  const NaturalNeighborSets sets(nodes);
  std::vector<std::vector<int>> found(vertices.size());
  std::vector<char> which(vertices.size(), 1);
  which[5] = 0;
  sets.for_each(vertices, which, [&](int v, std::span<const int> n) { found[v].assign(n.begin(), n.end()); });
  int compared = 0;
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    if (!which[v]) {
      EXPECT_TRUE(found[v].empty()) << "vertex " << v << " was not asked for";
      continue;
    }
    ASSERT_EQ(deformer.binding(static_cast<int>(v)), VertexBinding::Free);
    std::vector<int> expected;
    for (const NeighborWeight& w : deformer.row(static_cast<int>(v)))
      if (w.u > 0) expected.push_back(w.id);
    EXPECT_EQ(found[v], expected) << "vertex " << v;
    compared += !expected.empty();
  }
  EXPECT_EQ(compared, static_cast<int>(vertices.size()) - 1);
}

TEST(NaturalNeighborSets, AreEmptyOutsideTheHull) {
  const std::vector<glm::dvec3> nodes{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.2, 0.2, 0.2}};
  const std::vector<glm::dvec3> vertices{{0.1, 0.1, 0.1}, {2, 2, 2}};
  const NaturalNeighborSets sets(nodes);
  std::vector<std::vector<int>> found(2);
  sets.for_each(vertices, {}, [&](int v, std::span<const int> n) { found[v].assign(n.begin(), n.end()); });
  EXPECT_FALSE(found[0].empty());
  EXPECT_TRUE(found[1].empty());
}

}  // namespace
}  // namespace handrig
