// Pixels to rays and points to pixels, in the camera's pinhole model.
#include "view/projection.h"

#include <cmath>

namespace handrig::view {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// tan of half the vertical field of view.
double half_height(const Camera& camera) { return std::tan(camera.fov_y_deg * kPi / 360.0); }

}  // namespace

Ray pixel_ray(const Camera& camera, const Viewport& viewport, const Pixel& pixel) {
  const double ty = half_height(camera), tx = ty * viewport.aspect();
  const double ndc_x = 2 * pixel.x / viewport.width - 1;
  const double ndc_y = 1 - 2 * pixel.y / viewport.height;
  const Vec3 d = camera.forward() + camera.right() * (ndc_x * tx) + camera.up() * (ndc_y * ty);
  return {camera.eye(), d / norm(d)};
}

std::optional<ScreenPoint> project(const Camera& camera, const Viewport& viewport, const Vec3& point) {
  const Vec3 o = point - camera.eye();
  const double depth = dot(o, camera.forward());
  if (!(depth > 0)) return std::nullopt;
  const double ty = half_height(camera), tx = ty * viewport.aspect();
  const double ndc_x = dot(o, camera.right()) / (depth * tx);
  const double ndc_y = dot(o, camera.up()) / (depth * ty);
  return ScreenPoint{{(ndc_x + 1) * 0.5 * viewport.width, (1 - ndc_y) * 0.5 * viewport.height}, depth};
}

}  // namespace handrig::view
