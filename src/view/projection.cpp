// Pixels to rays and points to pixels through the camera's matrices (glm::unProject, glm::project).
// GLM's window coordinates have y up from the bottom row; ours have y down from the top.
#include "view/projection.h"

#include <glm/gtc/matrix_transform.hpp>

namespace handrig::view {
namespace {

glm::dvec4 window(const Viewport& viewport) { return {0, 0, viewport.width, viewport.height}; }

}  // namespace

Ray pixel_ray(const Camera& camera, const Viewport& viewport, const Pixel& pixel) {
  const glm::dmat4 view = camera.view_matrix(), projection = camera.projection_matrix(viewport.aspect());
  const double y = viewport.height - pixel.y;
  const glm::dvec3 near = glm::unProject(glm::dvec3{pixel.x, y, 0}, view, projection, window(viewport));
  const glm::dvec3 far = glm::unProject(glm::dvec3{pixel.x, y, 1}, view, projection, window(viewport));
  const glm::dvec3 direction = glm::normalize(far - near);
  if (camera.orthographic) return {near - direction * camera.near_plane, direction};
  return {camera.eye(), direction};
}

std::optional<ScreenPoint> project(const Camera& camera, const Viewport& viewport, const glm::dvec3& point) {
  const glm::dmat4 view = camera.view_matrix();
  const double depth = -(view * glm::dvec4(point, 1)).z;
  if (!(depth > 0)) return std::nullopt;
  const glm::dvec3 w = glm::project(point, view, camera.projection_matrix(viewport.aspect()), window(viewport));
  return ScreenPoint{{w.x, viewport.height - w.y}, depth};
}

}  // namespace handrig::view
