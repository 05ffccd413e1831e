#include "ui/framing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dffd/box3.h"

namespace handrig::ui {
namespace {

double free_aspect(const view::Viewport& viewport, double free_fraction) {
  return viewport.aspect() * std::clamp(free_fraction, 0.05, 1.0);
}

double radians(double degrees) { return degrees * std::numbers::pi / 180; }

}  // namespace

view::Camera framed_view(const editor::EditorState& state, view::NamedView named, double free_fraction) {
  return view::frame_box(editor::box_of(state.skin()), named, free_aspect(state.view.viewport, free_fraction),
                         state.view.camera.fov_y_deg);
}

view::Camera framed_all(const editor::EditorState& state, double free_fraction) {
  const Box3 box = editor::box_of(state.skin());
  const view::Camera& current = state.view.camera;
  const double aspect = free_aspect(state.view.viewport, free_fraction);
  view::Camera camera = view::frame_box(box, state.view.named_view, aspect, current.fov_y_deg);
  camera.yaw_deg = current.yaw_deg;
  camera.pitch_deg = current.pitch_deg;
  // The nearest distance at which every corner of the box projects inside the free middle.
  constexpr double kMargin = 0.08;
  const double ty = std::tan(radians(current.fov_y_deg) / 2) * (1 - kMargin), tx = ty * aspect;
  const glm::dvec3 right = camera.right(), up = camera.up(), forward = camera.forward();
  double distance = 0.5;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner{k & 1 ? box.hi.x : box.lo.x, k & 2 ? box.hi.y : box.lo.y, k & 4 ? box.hi.z : box.lo.z};
    const glm::dvec3 c = corner - box.center();
    distance = std::max({distance, std::abs(glm::dot(c, right)) / tx - glm::dot(c, forward), std::abs(glm::dot(c, up)) / ty - glm::dot(c, forward)});
  }
  camera.dolly(distance / camera.distance);
  return camera;
}

double units_per_pixel(const view::Camera& camera, const view::Viewport& viewport) {
  return 2 * camera.distance * std::tan(radians(camera.fov_y_deg) / 2) / viewport.height;
}

}  // namespace handrig::ui
