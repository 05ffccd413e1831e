// Query points on a Delaunay sphere through many cospherical points, within rounding of facets'
// circumcircles: the coordinates there are the continuous value, whatever the triangulation of the
// cospherical points.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "dffd/delaunay.h"
#include "dffd/sibson.h"
#include "support/cgal_reference.h"

namespace handrig {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dvec3 on_circle(double y, double angle) { return {std::cos(angle), y, std::sin(angle)}; }

// A ring of 16 points at y = 0 and one point at y = 0.5 on the coaxial circle of the same radius
// (so on one sphere with the ring), inside a box; queries on that second circle are on the sphere.
std::vector<glm::dvec3> two_coaxial_circles() {
  std::vector<glm::dvec3> points;
  for (int i = 0; i < 8; ++i) points.push_back({i & 1 ? 2.0 : -2.0, i & 2 ? 2.0 : -1.5, i & 4 ? 2.0 : -2.0});
  for (int k = 0; k < 16; ++k) points.push_back(on_circle(0.0, 2 * kPi * k / 16));
  points.push_back(on_circle(0.5, 0.0));
  return points;
}

double largest_difference(const std::vector<NeighborWeight>& a, const std::vector<NeighborWeight>& b) {
  std::map<int, double> d;
  for (const auto& e : a) d[e.id] += e.u;
  for (const auto& e : b) d[e.id] -= e.u;
  double largest = 0;
  for (const auto& [id, x] : d) largest = std::max(largest, std::abs(x));
  return largest;
}

TEST(Cospherical, QueriesOnTheSphereGetTheContinuousValue) {
  const std::vector<glm::dvec3> points = two_coaxial_circles();
  const Delaunay dt(points, {});
  SibsonQuery ours(dt.tets());
  testing::CgalSibson cgal(points);
  std::vector<NeighborWeight> at, above, below;
  for (int j = 1; j < 16; ++j) {
    const glm::dvec3 x = on_circle(0.5, 2 * kPi * j / 16);
    ASSERT_EQ(ours.compute(x, at), SibsonStatus::Inside);
    // CGAL just off the sphere on either side: the limit, to about the offset.
    ASSERT_TRUE(cgal.coordinates(x * (1 + 1e-9), above));
    ASSERT_TRUE(cgal.coordinates(x * (1 - 1e-9), below));
    EXPECT_LE(largest_difference(above, below), 1e-7) << "query " << j;
    EXPECT_LE(largest_difference(at, above), 1e-7) << "query " << j;
  }
}

}  // namespace
}  // namespace handrig
