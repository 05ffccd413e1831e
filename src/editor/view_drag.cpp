#include "editor/view_drag.h"

#include <cmath>
#include <numbers>

#include "editor/rig_lookup.h"

namespace handrig::editor {

glm::dvec3 view_plane_offset(const view::Camera& camera, const view::Viewport& viewport, const glm::dvec3& at, double dx, double dy) {
  const std::optional<view::ScreenPoint> s = view::project(camera, viewport, at);
  if (!s) return {};
  const double per_pixel = 2 * (camera.orthographic ? camera.distance : s->depth) * std::tan(camera.fov_y_deg * std::numbers::pi / 360) / viewport.height;
  return (camera.right() * dx - camera.up() * dy) * per_pixel;
}

std::vector<std::pair<int, glm::dvec3>> dragged_points(const EditorState& state, const std::vector<int>& ids, double dx, double dy) {
  const Rig& rig = state.rig();
  glm::dvec3 centroid;
  for (const int id : ids) centroid += state.control_pose().positions[point_index_of(rig, id)];
  if (!ids.empty()) centroid = centroid * (1.0 / static_cast<double>(ids.size()));
  const glm::dvec3 posed = view_plane_offset(state.view.camera, state.view.viewport, centroid, dx, dy);
  const std::vector<Rigid> world = forward_kinematics(rig.skeleton, state.angles());
  std::vector<std::pair<int, glm::dvec3>> targets;
  for (const int id : ids) {
    const int k = point_index_of(rig, id);
    const glm::dmat3 r = point_transform(rig.skeleton, state.motions().motions[k], state.angles(), world).rotation;
    targets.emplace_back(id, rig.points[k].position + glm::transpose(r) * posed);
  }
  return targets;
}

glm::dvec3 dragged_joint_center(const EditorState& state, int joint, double dx, double dy) {
  const Skeleton& skeleton = state.rig().skeleton;
  const std::vector<Rigid> world = forward_kinematics(skeleton, state.angles());
  const Joint& j = skeleton.joint(joint);
  const Rigid parent = j.parent < 0 ? Rigid{} : world[j.parent];
  const glm::dvec3 posed = view_plane_offset(state.view.camera, state.view.viewport, parent(j.center), dx, dy);
  return j.center + glm::transpose(parent.rotation) * posed;
}

}  // namespace handrig::editor
