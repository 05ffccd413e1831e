#include "window_geometry.h"

#include <cmath>
#include <stdexcept>

#include "ui/editor_scene.h"
#include "ui/panel_layout.h"

namespace handrig::ui_test {

WindowGeometry::WindowGeometry(const std::string& rig, int width, int height, view::NamedView view)
    : workspace_(ui::Workspace::open(rig, {.viewport = {width, height}})) {
  workspace_.free_fraction = ui::layout_panels(width, height, 0, 1).free_fraction;
  workspace_.set_viewport({width, height});
  workspace_.set_view(view);
}

WindowGeometry::Point WindowGeometry::of(const glm::dvec3& world) const {
  const auto& state = workspace_.state();
  const auto s = view::project(state.view.camera, state.view.viewport, world);
  if (!s) throw std::runtime_error("the point is behind the camera");
  return {static_cast<int>(std::lround(s->pixel.x)), static_cast<int>(std::lround(s->pixel.y))};
}

WindowGeometry::Point WindowGeometry::joint(const std::string& name) const {
  const auto& state = workspace_.state();
  const auto j = state.rig().skeleton.find(name);
  if (!j) throw std::runtime_error("no joint " + name);
  std::vector<glm::dvec3> centres;
  ui::shown_joint_centres(state, false, centres);
  return of(centres[*j]);
}

WindowGeometry::Point WindowGeometry::finger_skin_between_joints() const {
  const auto& skin = workspace_.state().skin();
  std::size_t best = 0;
  for (std::size_t v = 0; v < skin.size(); ++v)
    if (std::abs(skin[v].y - 3.5) < 0.4 && skin[v].z > skin[best].z) best = v;
  return of(skin[best]);
}

}  // namespace handrig::ui_test
