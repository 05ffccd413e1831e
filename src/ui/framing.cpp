#include "ui/framing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dffd/box3.h"
#include "ui/editor_scene.h"

namespace handrig::ui {
namespace {

double free_aspect(const view::Viewport& viewport, double free_fraction) {
  return viewport.aspect() * std::clamp(free_fraction, 0.05, 1.0);
}

double radians(double degrees) { return degrees * std::numbers::pi / 180; }

}  // namespace

view::Camera framed_view(const editor::EditorState& state, view::NamedView named, double free_fraction) {
  return view::frame_box(state.skin_box(), named, free_aspect(state.view.viewport, free_fraction),
                         state.view.camera.fov_y_deg);
}

view::Camera framed_all(const editor::EditorState& state, double free_fraction) {
  return framed_box(state, state.skin_box(), free_fraction);
}

view::Camera framed_selection(const editor::EditorState& state, double free_fraction) {
  std::vector<glm::dvec3> points;
  const auto& rig = state.rig();
  const auto add_point = [&](int id) {
    for (std::size_t k = 0; k < rig.points.size(); ++k)
      if (rig.points[k].id == id) points.push_back(state.control_pose().positions[k]);
  };
  for (const int id : state.selection.points) add_point(id);
  if (state.selection.wrinkle)
    for (const Wrinkle& w : rig.wrinkles)
      if (w.name == *state.selection.wrinkle) {
        for (const int id : w.wrinkle_points) add_point(id);
        for (const int id : w.influenced_points) add_point(id);
      }
  if (state.selection.joint) {
    std::vector<glm::dvec3> centres;
    shown_joint_centres(state, false, centres);
    for (std::size_t j = 0; j < rig.skeleton.size(); ++j)
      if (rig.skeleton.joint(static_cast<int>(j)).name == *state.selection.joint && j < centres.size()) points.push_back(centres[j]);
  }
  if (points.empty()) return framed_all(state, free_fraction);
  Box3 box = editor::box_of(points);
  // A margin of 5% of the skin's size, so that one point is framed with the skin around it.
  const double pad = 0.05 * state.skin_box().diagonal();
  box.lo = box.lo - glm::dvec3{pad, pad, pad};
  box.hi = box.hi + glm::dvec3{pad, pad, pad};
  return framed_box(state, box, free_fraction);
}

view::Camera framed_box(const editor::EditorState& state, const Box3& box, double free_fraction) {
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
