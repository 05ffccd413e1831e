// Golden images of the one-finger test rig through ui::build_rig_scene: at rest, bent (mcp 45,
// pip 90), the rig overlay in x-ray on the bent finger with two points, the pip wrinkle and the
// pip joint selected, and the heat map of standard point 149 on the back of the finger.
#include "golden_cases.h"
#include "rig_shots.h"

using namespace handrig;
using namespace handrig::render::testing;

namespace {

GoldenShot finger_shot(const PoseAngles& pose, const ui::RigLayers& layers, view::NamedView v,
                       const ui::RigSelection& selection = {}) {
  const RigShot shot = shoot(load_test_rig(finger_rig_path()), pose, layers, selection);
  return {shot.scene, framing(shot, v, 4.0 / 3)};
}

}  // namespace

HANDRIG_GOLDEN(rig_finger_rest) { return finger_shot({}, {}, view::NamedView::three_quarter); }

HANDRIG_GOLDEN(rig_finger_bent) { return finger_shot(finger_bent_pose(), {}, view::NamedView::three_quarter); }

HANDRIG_GOLDEN(rig_finger_overlay) {
  const ui::RigLayers layers{.controls = true, .wrinkles = true, .skeleton = true, .xray = true};
  GoldenShot shot = finger_shot(finger_bent_pose(), layers, view::NamedView::three_quarter,
                                {.points = {149, 163}, .wrinkle = "pip", .joint = "pip"});
  shot.width = 640;
  shot.height = 480;
  return shot;
}

HANDRIG_GOLDEN(rig_finger_heat) { return finger_shot({}, {.heat_point = 149}, view::NamedView::back); }
