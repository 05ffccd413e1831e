// Pixels to rays and back: the round trip is exact, pixel centres sit at +0.5, y grows downwards.
#include <gtest/gtest.h>

#include <cmath>

#include "view/camera.h"
#include "view/projection.h"

namespace handrig::view {
namespace {

constexpr double kPi = 3.14159265358979323846;

Camera test_camera() {
  Camera c;
  c.target = {1, 8, 0};
  c.distance = 35;
  c.yaw_deg = -45;
  c.pitch_deg = 25;
  c.fov_y_deg = 40;
  return c;
}

TEST(Projection, PixelToRayToPixelRoundTrips) {
  const Camera cam = test_camera();
  const Viewport vp{640, 480};
  for (int j = 0; j < vp.height; j += 37)
    for (int i = 0; i < vp.width; i += 41) {
      const Pixel px = pixel_center(i, j);
      const Ray ray = pixel_ray(cam, vp, px);
      EXPECT_NEAR(glm::length(ray.direction), 1, 1e-12);
      for (double t : {0.5, 20.0, 300.0}) {
        const auto s = project(cam, vp, ray.at(t));
        ASSERT_TRUE(s);
        EXPECT_NEAR(s->pixel.x, px.x, 1e-8);
        EXPECT_NEAR(s->pixel.y, px.y, 1e-8);
        EXPECT_NEAR(s->depth, t * glm::dot(ray.direction, cam.forward()), 1e-8);
      }
    }
}

TEST(Projection, PointToPixelToRayPassesThroughThePoint) {
  const Camera cam = test_camera();
  const Viewport vp{300, 500};
  for (const glm::dvec3 p : {glm::dvec3{0, 0, 0}, glm::dvec3{4, 12, -3}, glm::dvec3{-2, 5, 6}}) {
    const auto s = project(cam, vp, p);
    ASSERT_TRUE(s);
    const Ray ray = pixel_ray(cam, vp, s->pixel);
    const glm::dvec3 to_p = p - ray.origin;
    EXPECT_NEAR(glm::length(glm::cross(to_p, ray.direction)), 0, 1e-9 * glm::length(to_p));
    EXPECT_GT(glm::dot(to_p, ray.direction), 0);
  }
}

TEST(Projection, ImageCentreIsTheViewDirectionAndTheTargetProjectsThere) {
  const Camera cam = test_camera();
  const Viewport vp{640, 480};
  const Ray ray = pixel_ray(cam, vp, {320, 240});
  EXPECT_NEAR(glm::dot(ray.direction, cam.forward()), 1, 1e-12);
  const auto s = project(cam, vp, cam.target);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->pixel.x, 320, 1e-9);
  EXPECT_NEAR(s->pixel.y, 240, 1e-9);
  EXPECT_NEAR(s->depth, cam.distance, 1e-9);
}

TEST(Projection, CornersOfTheImageAreTheFrustumEdgesAndYGrowsDown) {
  const Camera cam = test_camera();
  const Viewport vp{640, 480};
  const double ty = std::tan(cam.fov_y_deg * kPi / 360), tx = ty * vp.aspect();
  const Ray top_left = pixel_ray(cam, vp, {0, 0});
  const glm::dvec3 expected = cam.forward() + cam.right() * -tx + cam.up() * ty;
  EXPECT_NEAR(glm::length(top_left.direction - glm::normalize(expected)), 0, 1e-12);
  EXPECT_DOUBLE_EQ(pixel_center(0, 0).x, 0.5);
  EXPECT_DOUBLE_EQ(pixel_center(3, 7).y, 7.5);
  const auto above = project(cam, vp, cam.target + cam.up());
  ASSERT_TRUE(above);
  EXPECT_LT(above->pixel.y, 240);
}

TEST(Projection, PointsBehindTheEyeDoNotProject) {
  const Camera cam = test_camera();
  const Viewport vp{64, 64};
  EXPECT_FALSE(project(cam, vp, cam.eye() - cam.forward()));
  EXPECT_FALSE(project(cam, vp, cam.eye()));
}

}  // namespace
}  // namespace handrig::view
