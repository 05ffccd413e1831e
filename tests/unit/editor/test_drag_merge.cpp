// Drags: consecutive drag commands on one joint, or one set of points, merge into one undo step
// until the drag ends; moves happen at rest in the view plane, and a dragged constraint point
// re-binds to the vertex nearest to where it is dropped.
#include <gtest/gtest.h>

#include "editor/joint_commands.h"
#include "editor/point_commands.h"
#include "editor/pose_commands.h"
#include "editor/view_drag.h"
#include "editor_fixture.h"

namespace handrig::editor {
namespace {

using testing::finger_editor;
using testing::same_state;
using testing::snapshot;

glm::dvec3 position(const Editor& e, int id) { return e.state().rig().points[*e.state().rig().point_index(id)].position; }

TEST(Drag, AnglesOfOneJointMergeIntoOneStepUntilTheDragEnds) {
  Editor editor = finger_editor();
  const testing::Snapshot start = snapshot(editor);
  for (const double a : {10.0, 20.0, 35.0}) editor.drag(set_joint_angle("pip", "flex", a));
  EXPECT_EQ(editor.undo_depth(), 1u);
  const testing::Snapshot first = snapshot(editor);
  editor.end_drag();
  editor.drag(set_joint_angle("pip", "flex", 50));
  EXPECT_EQ(editor.undo_depth(), 2u);
  editor.drag(set_joint_angle("mcp", "flex", 5));  // another joint: another step
  EXPECT_EQ(editor.undo_depth(), 3u);
  editor.undo();
  editor.undo();
  EXPECT_TRUE(same_state(first, editor));
  editor.undo();
  EXPECT_TRUE(same_state(start, editor));
  editor.redo();
  EXPECT_TRUE(same_state(first, editor));
}

TEST(Drag, MovesOfOneSetOfPointsMerge) {
  Editor editor = finger_editor();
  const testing::Snapshot start = snapshot(editor);
  const glm::dvec3 p = position(editor, 170), q = position(editor, 171);
  for (int k = 1; k <= 4; ++k) editor.drag(move_points({{170, p + glm::dvec3{0.02 * k, 0, 0}}, {171, q + glm::dvec3{0.02 * k, 0, 0}}}));
  EXPECT_EQ(editor.undo_depth(), 1u);
  editor.drag(move_points({{170, p}}));  // another set
  EXPECT_EQ(editor.undo_depth(), 2u);
  editor.undo();
  editor.undo();
  EXPECT_TRUE(same_state(start, editor));
}

TEST(Drag, AnEditBetweenTwoDragsSeparatesThem) {
  Editor editor = finger_editor();
  editor.drag(move_joint_center("pip", {0, 5.1, 0}));
  editor.execute(set_joint_angle("mcp", "flex", 5));
  editor.drag(move_joint_center("pip", {0, 5.2, 0}));
  EXPECT_EQ(editor.undo_depth(), 3u);
}

TEST(Drag, InTheViewPlaneAtRest) {
  Editor editor = finger_editor();
  editor.set_view(view::NamedView::back);  // right = +x, up = +y
  const glm::dvec3 p = position(editor, 170);
  const auto targets = dragged_points(editor.state(), {170}, 10, -20);
  ASSERT_EQ(targets.size(), 1u);
  const glm::dvec3 d = targets[0].second - p;
  EXPECT_GT(d.x, 0);
  EXPECT_GT(d.y, 0);
  EXPECT_NEAR(d.z, 0, 1e-12);
  EXPECT_NEAR(d.y / d.x, 2, 1e-9);
}

TEST(Drag, APosedPointMovesWithTheCursorOnThePosedSkin) {
  // pip bent 90 degrees about -x: a rest displacement d shows as (d.x, d.z, -d.y). Dragging up on
  // the screen (-y pixels) from the back view must move the posed point along +y.
  Editor editor = finger_editor();
  editor.execute(set_joint_angle("pip", "flex", 90));
  editor.set_view(view::NamedView::back);
  const int k = *editor.state().rig().point_index(170);
  const glm::dvec3 before = editor.state().control_pose().positions[k];
  editor.execute(move_points(dragged_points(editor.state(), {170}, 0, -10)));
  const glm::dvec3 after = editor.state().control_pose().positions[k];
  EXPECT_GT(after.y - before.y, 0.05);
  EXPECT_NEAR(after.x - before.x, 0, 1e-9);
  EXPECT_NEAR(after.z - before.z, 0, 1e-9);
}

TEST(Drag, AJointCentreUnderABentParentFollowsTheCursor) {
  // mcp bent 90 degrees about -x: pip's centre (0, 5, 0) shows at (0, 2, -3). Dragging it right on
  // the screen from the back view moves it along +x, posed and at rest alike; dragging it up
  // (-y pixels) moves its posed centre up, its rest centre towards +z.
  Editor editor = finger_editor();
  editor.execute(set_joint_angle("mcp", "flex", 90));
  editor.set_view(view::NamedView::back);
  const glm::dvec3 right = dragged_joint_center(editor.state(), 1, 10, 0) - glm::dvec3{0, 5, 0};
  EXPECT_GT(right.x, 0.05);
  EXPECT_NEAR(right.y, 0, 1e-9);
  EXPECT_NEAR(right.z, 0, 1e-9);
  const glm::dvec3 up = dragged_joint_center(editor.state(), 1, 0, -10) - glm::dvec3{0, 5, 0};
  EXPECT_GT(up.z, 0.05);
  EXPECT_NEAR(up.x, 0, 1e-9);
  EXPECT_NEAR(up.y, 0, 1e-9);
  for (int k = 1; k <= 3; ++k) editor.drag(move_joint_center("pip", dragged_joint_center(editor.state(), 1, 0, -3)));
  EXPECT_EQ(editor.undo_depth(), 2u);
}

TEST(Drag, AConstraintPointRebindsToTheNearestVertex) {
  Editor editor = finger_editor();
  const Mesh& mesh = editor.state().mesh();
  const RigPoint& before = editor.state().rig().points[*editor.state().rig().point_index(131)];
  const int old_vertex = *before.vertex;
  // Drop it just off vertex 140's place (free: no constraint point holds it).
  int target = -1;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    bool held = false;
    for (const RigPoint& q : editor.state().rig().points) held = held || q.vertex == static_cast<int>(v);
    if (!held && mesh.positions[v].y > 3 && mesh.positions[v].y < 4) {
      target = static_cast<int>(v);
      break;
    }
  }
  ASSERT_GE(target, 0);
  editor.execute(move_points({{131, mesh.positions[target] + glm::dvec3{0.01, 0.01, 0}}}));
  const RigPoint& after = editor.state().rig().points[*editor.state().rig().point_index(131)];
  EXPECT_EQ(after.vertex, target);
  EXPECT_EQ(after.position, mesh.positions[target]);
  EXPECT_NE(old_vertex, target);
  EXPECT_EQ(editor.state().skin()[target], after.position);  // at rest its vertex sits on it
}

}  // namespace
}  // namespace handrig::editor
