// Nearest projected point to a pixel.
#include "view/point_picking.h"

#include <cmath>

namespace handrig::view {

std::optional<PointHit> pick_nearest_point(const Camera& camera, const Viewport& viewport,
                                           std::span<const glm::dvec3> points, const Pixel& pixel, double radius_px) {
  std::optional<PointHit> best;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto s = project(camera, viewport, points[i]);
    if (!s) continue;
    const double d = std::hypot(s->pixel.x - pixel.x, s->pixel.y - pixel.y);
    if (!(d <= radius_px)) continue;
    const bool better = !best || d < best->pixel_distance - 0.5 ||
                        (d <= best->pixel_distance + 0.5 && s->depth < best->depth);
    if (better) best = PointHit{static_cast<int>(i), d, s->depth};
  }
  return best;
}

}  // namespace handrig::view
