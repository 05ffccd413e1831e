#pragma once
// Nearest of a set of points (control points, joints) to a pixel, within a pixel radius.
#include <optional>
#include <span>

#include <glm/glm.hpp>

#include "view/camera.h"
#include "view/projection.h"

namespace handrig::view {

struct PointHit {
  int index = -1;             ///< into the points given
  double pixel_distance = 0;  ///< from the clicked pixel to the point's projection, pixels
  double depth = 0;           ///< of the point along the view direction, cm
};

/// The point whose projection lies nearest to `pixel`, if within `radius_px` pixels (inclusive);
/// points behind the eye are ignored. Projections less than 0.5 pixel apart count as a tie, won by
/// the point nearer the eye. Nullopt when no point is close enough (a click on nothing).
std::optional<PointHit> pick_nearest_point(const Camera& camera, const Viewport& viewport,
                                           std::span<const glm::dvec3> points, const Pixel& pixel, double radius_px);

}  // namespace handrig::view
