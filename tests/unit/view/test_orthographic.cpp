// The orthographic camera: a point's pixel does not depend on its depth, rays through pixels are
// parallel to the view direction and land back on their pixel, and the target plane shows as
// large as in perspective.
#include <gtest/gtest.h>

#include "view/camera.h"
#include "view/projection.h"

namespace handrig::view {
namespace {

TEST(Orthographic, PixelsDoNotDependOnDepthAndRaysAreParallel) {
  Camera camera;
  camera.target = {1, 2, 3};
  camera.distance = 30;
  camera.yaw_deg = 35;
  camera.pitch_deg = 20;
  const Viewport viewport{640, 480};
  Camera perspective = camera;
  camera.orthographic = true;
  const glm::dvec3 offset = camera.right() * 2.0 + camera.up() * 1.0;
  const auto at_target = project(camera, viewport, camera.target + offset);
  const auto nearer = project(camera, viewport, camera.target + offset - camera.forward() * 10.0);
  ASSERT_TRUE(at_target && nearer);
  EXPECT_NEAR(at_target->pixel.x, nearer->pixel.x, 1e-9);
  EXPECT_NEAR(at_target->pixel.y, nearer->pixel.y, 1e-9);
  EXPECT_NEAR(at_target->depth - nearer->depth, 10, 1e-9);
  // On the target's plane the two projections agree.
  const auto seen = project(perspective, viewport, camera.target + offset);
  EXPECT_NEAR(seen->pixel.x, at_target->pixel.x, 1e-9);
  EXPECT_NEAR(seen->pixel.y, at_target->pixel.y, 1e-9);
  for (const Pixel p : {Pixel{10, 20}, Pixel{320, 240}, Pixel{600, 470}}) {
    const Ray ray = pixel_ray(camera, viewport, p);
    EXPECT_NEAR(glm::length(ray.direction - camera.forward()), 0, 1e-9);
    const auto back = project(camera, viewport, ray.at(camera.distance));
    ASSERT_TRUE(back);
    EXPECT_NEAR(back->pixel.x, p.x, 1e-6);
    EXPECT_NEAR(back->pixel.y, p.y, 1e-6);
  }
}

}  // namespace
}  // namespace handrig::view
