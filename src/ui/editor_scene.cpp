#include "ui/editor_scene.h"

#include <algorithm>

#include "editor/wrinkle_influence.h"
#include "render/skin_texture.h"
#include "ui/heat_map.h"
#include "view/camera.h"

namespace handrig::ui {

RigLayers layers_of(const DisplaySettings& display, std::optional<int> heat_point) {
  RigLayers layers;
  layers.skin = display.skin;
  layers.wireframe = display.wireframe;
  layers.xray = display.xray;
  layers.controls = display.controls;
  layers.wrinkles = display.wrinkles;
  layers.skeleton = display.skeleton;
  layers.cage = display.cage;
  layers.unassigned = display.unassigned;
  layers.texture = display.texture;
  if (display.heat) layers.heat_point = heat_point;
  layers.only_selected_wrinkle = display.only_wrinkle || display.influence;
  return layers;
}

void shown_joint_centres(const editor::EditorState& state, bool rest, std::vector<glm::dvec3>& out) {
  const Skeleton& skeleton = state.rig().skeleton;
  posed_joint_centres(skeleton, forward_kinematics(skeleton, rest ? skeleton.rest_angles() : state.angles()), out);
}

void EditorScene::update_wrinkle_heat(const editor::EditorState& state, const std::string& wrinkle) {
  if (heat_wrinkle_ == wrinkle && heat_skin_version_ == state.skin_version()) return;
  heat_changed_ = true;
  const std::vector<double> motion = editor::wrinkle_motion(state, wrinkle);
  const double top = motion.empty() ? 0.0 : *std::max_element(motion.begin(), motion.end());
  heat_.resize(motion.size());
  for (std::size_t v = 0; v < motion.size(); ++v) heat_[v] = top > 0 ? static_cast<float>(motion[v] / top) : 0.f;
  heat_wrinkle_ = wrinkle;
  heat_point_.reset();
  heat_skin_version_ = state.skin_version();
}

void EditorScene::update_heat(const editor::EditorState& state, std::optional<int> point) {
  if (!point) {
    heat_.clear();
    heat_point_.reset();
    heat_wrinkle_.clear();
    return;
  }
  heat_wrinkle_.clear();
  // The rows alone make the heat map: a pose edit keeps it.
  if (heat_point_ == point && heat_frozen_version_ == state.frozen_version()) return;
  heat_changed_ = true;
  heat_of_control(state.deformer().deformer(), state.deformer().control_of_id(*point), heat_);
  heat_point_ = point;
  heat_frozen_version_ = state.frozen_version();
  heat_skin_version_ = 0;
}

const std::shared_ptr<const render::Image>& EditorScene::texture_of(const editor::EditorState& state) {
  const editor::RigDocument& document = state.document();
  if (texture_source_ == document.base_colour) return texture_;
  texture_source_ = document.base_colour;
  texture_ = render::base_colour_texture(document.base_colour.get(), document.mesh);
  return texture_;
}

const render::Scene& EditorScene::build(const editor::EditorState& state, const DisplaySettings& display) {
  const Rig& rig = state.rig();
  std::optional<int> first_selected;
  if (!state.selection.points.empty() && rig.point_index(state.selection.points.front()))
    first_selected = state.selection.points.front();
  RigLayers layers = layers_of(display, first_selected);
  heat_changed_ = false;
  // The wrinkle's motion takes the heat layer over from the point's (posed skin only).
  const bool wrinkle_heat = display.influence && !display.show_rest && state.selection.wrinkle &&
                            rig.wrinkle_index(*state.selection.wrinkle).has_value();
  if (wrinkle_heat) {
    layers.heat_point.reset();
    layers.heat_values = true;
    update_wrinkle_heat(state, *state.selection.wrinkle);
  } else {
    update_heat(state, layers.heat_point);
  }

  std::uint64_t changed_since = 0;
  if (state.skin_version() != shown_skin_version_ || display.show_rest != shown_rest_ || layers.heat_point != shown_heat_point_ ||
      heat_wrinkle_ != shown_heat_wrinkle_ || heat_changed_) {
    // Only the posed skin moved, by the vertices the state lists: the scene copies those alone.
    const bool moved_only = !display.show_rest && shown_rest_ == display.show_rest && layers.heat_point == shown_heat_point_ &&
                            heat_wrinkle_ == shown_heat_wrinkle_ && !heat_changed_ && shown_skin_version_ != 0 &&
                            state.skin_change().from == shown_skin_version_ && shown_topology_version_ == state.topology_version();
    if (moved_only) changed_since = positions_version_;
    ++positions_version_;
    shown_skin_version_ = state.skin_version();
    shown_rest_ = display.show_rest;
    shown_heat_point_ = layers.heat_point;
    shown_heat_wrinkle_ = heat_wrinkle_;
    shown_topology_version_ = state.topology_version();
  }
  shown_joint_centres(state, display.show_rest, joints_);
  RigFrameView frame{.skin = state.skin(),
                     .point_positions = state.control_pose().positions,
                     .point_weights = state.control_pose().weights,
                     .joint_centres = joints_,
                     .heat = heat_,
                     .cage = cage_of(state.deformer().deformer()),
                     .topology_version = state.topology_version(),
                     .positions_version = positions_version_,
                     .changed_since = changed_since,
                     .changed = state.skin_change().vertices};
  if (display.show_rest) {
    rest_points_.clear();
    for (const RigPoint& p : rig.points) rest_points_.push_back(p.position);
    frame.skin = state.mesh().positions;
    frame.point_positions = rest_points_;
    frame.point_weights = {};
  }
  const RigSelection selection{state.selection.points, state.selection.wrinkle, state.selection.joint};
  const Box3& rest_box = state.rest_box();
  const OverlaySizes sizes = OverlaySizes::for_diagonal(rest_box.diagonal());
  scene_.display.grid = display.grid;
  build_rig_scene(rig, state.mesh(), frame, selection, layers, sizes, scene_);
  // Under the rest shape: the grid stays still while the hand is posed (and a drag redraws only
  // the pixels it changes).
  if (!rest_box.empty()) scene_.grid.box = std::array<glm::dvec3, 2>{rest_box.lo, rest_box.hi};
  else scene_.grid.box.reset();
  scene_.skin.texture = display.texture ? texture_of(state) : nullptr;
  return scene_;
}

}  // namespace handrig::ui
