#include "rig_shots.h"

#include <algorithm>
#include <cmath>

#include "render_support.h"

namespace handrig::render::testing {

TestRig load_test_rig(const std::string& path) {
  TestRig rig{load_rig(path), std::nullopt};
  rig.deformer.emplace(rig.loaded.rig, rig.loaded.mesh.positions);
  return rig;
}

std::string finger_rig_path() { return std::string(HANDRIG_SOURCE_DIR) + "/tests/data/rigs/finger.rig.json"; }
std::string hand_rig_path() { return std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.rig.json"; }

PoseAngles finger_bent_pose() { return {{"mcp", {{"flex", 45}}}, {"pip", {{"flex", 90}}}}; }

PoseAngles hand_fist_pose() {
  PoseAngles pose;
  for (const char* finger : {"index", "middle", "ring", "pinky"}) {
    const std::string f = finger;
    pose[f + "_mcp"]["flex"] = 80;
    pose[f + "_pip"]["flex"] = 95;
    pose[f + "_dip"]["flex"] = 60;
  }
  pose["thumb_cmc"] = {{"flex", 30}, {"abduct", 20}};
  pose["thumb_mcp"]["flex"] = 45;
  pose["thumb_ip"]["flex"] = 50;
  return pose;
}

RigShot shoot(const TestRig& rig, const PoseAngles& pose, const ui::RigLayers& layers,
              const ui::RigSelection& selection) {
  const JointAngles angles = resolve_pose(rig.loaded.rig.skeleton, pose, "test pose").angles;
  RigShot shot{ui::pose_rig(*rig.deformer, angles, layers.heat_point), {}};
  shot.scene = ui::rig_scene(*rig.deformer, rig.loaded.mesh, shot.posed, layers, selection);
  return shot;
}

view::Camera framing(const RigShot& shot, view::NamedView v, double aspect) {
  return view::frame_box(view::bounds_of(shot.posed.skin), v, aspect);
}

bool reads_as(const Rgb& c, SphereKind kind) {
  const double mine = chroma_distance(c, palette::of(kind));
  for (SphereKind other : {SphereKind::standard, SphereKind::constraint, SphereKind::inflation})
    if (other != kind && chroma_distance(c, palette::of(other)) <= mine) return false;
  return true;
}

}  // namespace handrig::render::testing
