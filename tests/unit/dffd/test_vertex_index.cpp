// The vertex index (src/dffd/vertex_index.h): ball queries agree with a scan of every vertex, and
// an index of no vertices finds none (CGAL's tree asserts it has points, so it is not built).
#include <gtest/gtest.h>

#include <algorithm>

#include "dffd/vertex_index.h"
#include "support/point_sets.h"

namespace handrig {
namespace {

TEST(VertexIndex, BallQueriesAgreeWithAScanOfEveryVertex) {
  const std::vector<glm::dvec3> points = testing::uniform_points(3000, 41);
  const VertexIndex index(points);
  for (const glm::dvec3& center : testing::uniform_points(20, 42)) {
    const double r2 = 0.02;
    std::vector<int> found;
    index.in_ball(center, r2, found);
    std::sort(found.begin(), found.end());
    std::vector<int> expected;
    for (std::size_t v = 0; v < points.size(); ++v)
      if (glm::dot(points[v] - center, points[v] - center) <= r2) expected.push_back(static_cast<int>(v));
    EXPECT_EQ(found, expected);
  }
}

TEST(VertexIndex, AnIndexOfNoVerticesFindsNone) {
  const VertexIndex index(std::vector<glm::dvec3>{});
  std::vector<int> found;
  index.in_ball({0, 0, 0}, 1e6, found);
  EXPECT_TRUE(found.empty());
}

}  // namespace
}  // namespace handrig
