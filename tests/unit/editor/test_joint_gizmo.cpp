// The Pose tool's gizmo rings: where they lie for the finger's joints, posed or not, which ring a
// pixel hits, and the angle a drag around a ring gives.
#include <gtest/gtest.h>

#include "editor/joint_gizmo.h"
#include "editor/pose_commands.h"
#include "editor_fixture.h"
#include "rig/skeleton.h"

namespace handrig::editor {
namespace {

using testing::finger_editor;

view::Pixel pixel_of(const Editor& editor, const glm::dvec3& world) {
  const auto sp = view::project(editor.state().view.camera, editor.state().view.viewport, world);
  EXPECT_TRUE(sp.has_value());
  return sp ? sp->pixel : view::Pixel{};
}

int joint(const Editor& editor, const std::string& name) { return *editor.state().rig().skeleton.find(name); }

TEST(JointGizmo, OneRingPerDofAroundThePosedCentreNormalToThePosedAxis) {
  Editor editor = finger_editor();
  editor.execute(set_joint_angle("mcp", "flex", 30));
  editor.execute(set_joint_angle("mcp", "abduct", 10));
  editor.execute(set_joint_angle("pip", "flex", 50));
  const EditorState& state = editor.state();
  const std::vector<Rigid> world = forward_kinematics(state.rig().skeleton, state.angles());
  const int mcp = joint(editor, "mcp"), pip = joint(editor, "pip");
  const std::vector<GizmoRing> rings = joint_rings(state, mcp);
  ASSERT_EQ(rings.size(), 2u);
  EXPECT_LT(rings[0].radius, rings[1].radius);
  const glm::dvec3 centre = world[mcp](state.rig().skeleton.joint(mcp).center);
  const glm::dvec3 bone = world[pip](state.rig().skeleton.joint(pip).center) - centre;
  // DOF 0 (flex) turns about the parent's (the world's) axis; DOF 1 rides on flex's turn.
  EXPECT_NEAR(glm::length(rings[0].axis - glm::dvec3{-1, 0, 0}), 0, 1e-12);
  EXPECT_NEAR(glm::length(rings[1].axis - axis_rotation({-1, 0, 0}, 30) * glm::dvec3{0, 0, 1}), 0, 1e-12);
  for (const GizmoRing& ring : rings) {
    EXPECT_NEAR(glm::length(ring.center - centre), 0, 1e-12);
    for (double t : {-90.0, 0.0, 45.0, 170.0}) {
      const glm::dvec3 r = ring.at(t) - ring.center;
      EXPECT_NEAR(glm::length(r), ring.radius, 1e-9);
      EXPECT_NEAR(glm::dot(r, ring.axis), 0, 1e-9) << "dof " << ring.dof << " at " << t;
    }
    // The mark of the current angle points along the posed bone, as seen in the ring's plane.
    const glm::dvec3 in_plane = glm::normalize(bone - ring.axis * glm::dot(bone, ring.axis));
    EXPECT_NEAR(glm::length((ring.at(ring.angle) - ring.center) / ring.radius - in_plane), 0, 1e-9) << "dof " << ring.dof;
  }
  // pip rides on mcp: its ring's axis is mcp's rotation of its own.
  const GizmoRing pip_ring = joint_rings(state, pip).at(0);
  EXPECT_NEAR(glm::length(pip_ring.axis - world[mcp].rotation * glm::dvec3{-1, 0, 0}), 0, 1e-12);
  EXPECT_DOUBLE_EQ(pip_ring.angle, 50);
}

TEST(JointGizmo, APixelOnARingHitsItAndTheJointCentreDoesNot) {
  Editor editor = finger_editor();
  editor.set_view(view::NamedView::side);
  const std::vector<GizmoRing> rings = joint_rings(editor.state(), joint(editor, "pip"));
  ASSERT_EQ(rings.size(), 1u);
  EXPECT_EQ(ring_at(rings, editor.state().view.camera, editor.state().view.viewport, pixel_of(editor, rings[0].at(123))), 0u);
  EXPECT_FALSE(ring_at(rings, editor.state().view.camera, editor.state().view.viewport, pixel_of(editor, rings[0].center)));
}

TEST(JointGizmo, ADragAroundARingTurnsByTheAngleSweptAndWholeTurnsAddUp) {
  Editor editor = finger_editor();
  editor.execute(set_joint_angle("pip", "flex", 20));
  editor.set_view(view::NamedView::side);  // flex's axis faces the camera: the ring is a circle
  const GizmoRing ring = joint_rings(editor.state(), joint(editor, "pip")).at(0);
  const EditorState& state = editor.state();
  RingDrag drag(ring, state.view.camera, state.view.viewport, pixel_of(editor, ring.at(20)));
  EXPECT_NEAR(drag.angle_at(pixel_of(editor, ring.at(60))), 60, 0.5);
  // Far outside the ring too: only the direction about the axis counts.
  EXPECT_NEAR(drag.angle_at(pixel_of(editor, ring.center + (ring.at(-10) - ring.center) * 3.0)), -10, 0.5);
  for (int step = 1; step <= 8; ++step) drag.angle_at(pixel_of(editor, ring.at(-10 + 45.0 * step)));
  EXPECT_NEAR(drag.angle_at(pixel_of(editor, ring.at(-10))), 350, 0.5);
}

TEST(JointGizmo, ARingSeenEdgeOnTurnsByTheMotionAlongItsProjectedTangent) {
  Editor editor = finger_editor();
  editor.set_view(view::NamedView::back);  // flex's axis runs across the image: the ring is a line
  const GizmoRing ring = joint_rings(editor.state(), joint(editor, "pip")).at(0);
  const EditorState& state = editor.state();
  // Grab the ring's point nearest the eye (angle 270 turns +y, the bone, towards +z), whose
  // back twin (angle 90) projects onto almost the same pixel; move along the way a positive
  // turn takes the front point.
  const view::Pixel start = pixel_of(editor, ring.at(270)), ahead = pixel_of(editor, ring.at(271));
  const glm::dvec2 step = glm::normalize(glm::dvec2{ahead.x - start.x, ahead.y - start.y});
  RingDrag drag(ring, state.view.camera, state.view.viewport, start);
  EXPECT_NEAR(drag.angle_at({start.x + 40 * step.x, start.y + 40 * step.y}), 20, 1e-9);
  EXPECT_NEAR(drag.angle_at({start.x - 40 * step.x, start.y - 40 * step.y}), -20, 1e-9);
}

}  // namespace
}  // namespace handrig::editor
