// Nearest point to a pixel within a radius: nearest wins, the radius is inclusive, ties go to the
// point nearer the eye, points behind the eye and clicks on nothing give nothing.
#include <gtest/gtest.h>

#include <vector>

#include "view/camera.h"
#include "view/point_picking.h"
#include "view/projection.h"

namespace handrig::view {
namespace {

class PointPicking : public ::testing::Test {
 protected:
  PointPicking() {
    cam.target = {0, 0, 0};
    cam.distance = 20;
  }
  Pixel at(const glm::dvec3& p) const { return project(cam, vp, p)->pixel; }

  Camera cam;
  Viewport vp{400, 300};
};

TEST_F(PointPicking, NearestProjectionWithinTheRadiusWins) {
  const std::vector<glm::dvec3> points{{0, 0, 0}, {1, 0, 0}, {3, 0, 0}};
  const Pixel click{at({1, 0, 0}).x + 2, at({1, 0, 0}).y - 1};
  const auto hit = pick_nearest_point(cam, vp, points, click, 10);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->index, 1);
  EXPECT_NEAR(hit->pixel_distance, std::sqrt(5.0), 1e-9);
  EXPECT_NEAR(hit->depth, 20, 1e-9);
}

TEST_F(PointPicking, TheRadiusIsInclusiveAndAClickOnNothingGivesNothing) {
  const std::vector<glm::dvec3> points{{0, 0, 0}};
  const Pixel c = at(points[0]);
  EXPECT_TRUE(pick_nearest_point(cam, vp, points, {c.x + 6, c.y}, 6));
  EXPECT_FALSE(pick_nearest_point(cam, vp, points, {c.x + 6.01, c.y}, 6));
  EXPECT_FALSE(pick_nearest_point(cam, vp, {}, c, 6));
}

TEST_F(PointPicking, PointsOnTheSameLineOfSightGoToTheOneNearerTheEye) {
  const glm::dvec3 eye = cam.eye(), far{0.3, 0.2, -5};
  const glm::dvec3 near = eye + (far - eye) * 0.5;
  const std::vector<glm::dvec3> points{far, near};
  const auto hit = pick_nearest_point(cam, vp, points, at(far), 4);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->index, 1);
}

TEST_F(PointPicking, PointsBehindTheEyeAreIgnored) {
  const glm::dvec3 behind = cam.eye() - cam.forward() * 5.0;
  const std::vector<glm::dvec3> points{behind};
  EXPECT_FALSE(pick_nearest_point(cam, vp, points, {200, 150}, 1000));
}

}  // namespace
}  // namespace handrig::view
