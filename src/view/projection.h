#pragma once
// Pixels <-> rays and points, for a camera and an image of a given size. Pixel coordinates are
// continuous, in pixels, x to the right and y down from the top-left corner of the image; pixel
// (i, j) covers [i, i+1) x [j, j+1) and its centre is (i + 0.5, j + 0.5). They agree with the
// camera's view and projection matrices and with the rows of a captured image (row 0 at the top).
#include <optional>

#include <glm/glm.hpp>

#include "view/camera.h"

namespace handrig::view {

/// Image size in pixels, both > 0.
struct Viewport {
  int width = 1;
  int height = 1;
  double aspect() const { return static_cast<double>(width) / height; }
};

/// A point of the image in continuous pixel coordinates (y down).
struct Pixel {
  double x = 0;
  double y = 0;
};

/// The centre of pixel (column i, row j).
inline Pixel pixel_center(int i, int j) { return {i + 0.5, j + 0.5}; }

/// A half-line: `origin` and unit `direction`, world units (cm).
struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;
  glm::dvec3 at(double t) const { return origin + direction * t; }
};

/// The ray from the eye through `pixel` (orthographic: from the pixel's point of the eye's plane,
/// along the view direction).
Ray pixel_ray(const Camera& camera, const Viewport& viewport, const Pixel& pixel);

/// Where a world point lands in the image.
struct ScreenPoint {
  Pixel pixel;   ///< may lie outside the image
  double depth;  ///< distance along the view direction from the eye, cm, > 0
};

/// Projects `point` to the image; nullopt when it lies behind the eye (depth <= 0).
std::optional<ScreenPoint> project(const Camera& camera, const Viewport& viewport, const glm::dvec3& point);

}  // namespace handrig::view
