// Every editor command followed by undo restores the exact previous state (rig equal, skin
// equal, selection equal), and redo the exact next state; on the one-finger rig, at rest and
// posed.
#include <gtest/gtest.h>

#include <functional>

#include "editor/joint_commands.h"
#include "editor/point_commands.h"
#include "editor/pose_commands.h"
#include "editor/rig_commands.h"
#include "editor/wrinkle_commands.h"
#include "editor_fixture.h"

namespace handrig::editor {
namespace {

using testing::finger_document;
using testing::finger_editor;
using testing::same_state;
using testing::snapshot;

/// One command and what to do before it.
struct Case {
  std::string name;
  std::function<void(Editor&)> setup;
  std::function<std::unique_ptr<Command>(const Editor&)> command;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

void nothing(Editor&) {}
void bent(Editor& e) { e.execute(set_joint_angle("pip", "flex", 60)); }

/// The finger's document with its rest mesh and points scaled by 1.1 about the origin: a stand-in
/// for what morphology will produce.
RigDocument scaled_finger() {
  RigDocument d = finger_document();
  for (glm::dvec3& p : d.mesh.positions) p = p * 1.1;
  for (RigPoint& p : d.rig.points) p.position = p.position * 1.1;
  d.mesh_file.clear();
  return d;
}

const SkinPick kMiddle{400, {1.0 / 3, 1.0 / 3, 1.0 / 3}};

std::vector<Case> cases() {
  return {
      {"SpawnStandard", nothing, [](const Editor&) { return spawn_point(PointKind::Standard, kMiddle); }},
      {"SpawnStandardPosed", bent, [](const Editor&) { return spawn_point(PointKind::Standard, kMiddle); }},
      {"SpawnConstraint", nothing, [](const Editor&) { return spawn_point(PointKind::Constraint, {400, {0.8, 0.1, 0.1}}); }},
      {"SpawnInflation", bent, [](const Editor&) { return spawn_point(PointKind::Inflation, {420, {0.2, 0.3, 0.5}}, 0.5); }},
      {"DeleteInfluencedPoint", nothing, [](const Editor&) { return delete_points({170}); }},
      {"DeleteInflationPoint", bent, [](const Editor&) { return delete_points({218}); }},
      {"DeleteLinePointsPosed", bent, [](const Editor&) { return delete_points({162, 163, 100}); }},
      {"MoveStandardPoint", nothing, [](const Editor&) { return move_points({{170, {0.1, 6.5, 1.5}}}); }},
      {"MoveConstraintPointRebinds", bent, [](const Editor&) { return move_points({{131, {0.9, 2.3, 0.8}}}); }},
      {"MakeConstraint", nothing, [](const Editor&) { return set_point_kind({170}, PointKind::Constraint); }},
      {"MakeStandard", bent, [](const Editor&) { return set_point_kind({131, 140}, PointKind::Standard); }},
      {"SetWeight", bent, [](const Editor&) { return set_point_weight({170, 171}, 2.5); }},
      {"CreateWrinkle", nothing, [](const Editor&) { return create_wrinkle("tip", "pip", "flex", {169, 170, 171}); }},
      {"AddToLine", bent, [](const Editor&) { return add_to_wrinkle("pip", WrinkleRole::line, {170}); }},
      {"AddToInfluenced", nothing, [](const Editor&) { return add_to_wrinkle("mcp", WrinkleRole::influenced, {131, 100}); }},
      {"RemoveFromLine", bent, [](const Editor&) { return remove_from_wrinkle("pip", WrinkleRole::line, {162, 163, 164, 166, 167, 168}); }},
      {"RemoveFromInfluenced", bent, [](const Editor&) { return remove_from_wrinkle("pip", WrinkleRole::influenced, {170}); }},
      {"SetAxisPoints", bent, [](const Editor&) { return set_axis_points("pip", 162, 166); }},
      {"SetAxisFrom", bent, [](const Editor&) { return set_axis_from("pip", "mcp"); }},
      {"RemoveInflationPoint", bent, [](const Editor&) { return set_inflation_point("pip", std::nullopt); }},
      {"SetInflationCurve", bent, [](const Editor&) { return set_inflation_curve("pip", {{0, 1}, {45, 2}, {90, 5}}); }},
      {"OpenLine", nothing, [](const Editor&) { return set_wrinkle_closed("pip", false); }},
      {"DeleteWrinkle", bent, [](const Editor&) { return delete_wrinkle("pip"); }},
      {"AddJoint", nothing, [](const Editor&) { return add_joint("dip", "pip", {0, 7.5, 0}); }},
      {"RemoveJoint", [](Editor& e) { e.execute(add_joint("dip", "pip", {0, 7.5, 0})); }, [](const Editor&) { return remove_joint("dip"); }},
      {"RenameJoint", bent, [](const Editor&) { return rename_joint("pip", "middle_pip"); }},
      {"ReparentJoint", bent, [](const Editor&) { return set_joint_parent("pip", std::nullopt); }},
      {"MoveJointCenter", bent, [](const Editor&) { return move_joint_center("pip", {0, 5.3, 0.1}); }},
      {"FitSkeleton", [](Editor& e) { e.execute(move_joint_center("pip", {0, 5.3, 0.1})); }, [](const Editor&) { return fit_skeleton(); }},
      {"SetJointAngle", nothing, [](const Editor&) { return set_joint_angle("mcp", "abduct", 15); }},
      {"SetPose", bent, [](const Editor&) { return set_pose({{"mcp", {{"flex", 30}, {"abduct", -5}}}}); }},
      {"RestPose", bent, [](const Editor&) { return rest_pose(); }},
      {"SetDegree", bent, [](const Editor&) { return set_degree(1); }},
      {"ReplaceDocument", bent, [](const Editor&) { return replace_document("morph", scaled_finger()); }},
  };
}

class UndoRedo : public ::testing::TestWithParam<Case> {};

TEST_P(UndoRedo, UndoRestoresThePreviousStateAndRedoTheNext) {
  Editor editor = finger_editor();
  GetParam().setup(editor);
  editor.select_points({161, 100});
  const std::size_t depth = editor.undo_depth();
  const testing::Snapshot before = snapshot(editor);
  editor.execute(GetParam().command(editor));
  const testing::Snapshot after = snapshot(editor);
  ASSERT_EQ(editor.undo_depth(), depth + 1);
  ASSERT_FALSE(after.rig == before.rig && after.selection == before.selection) << "the command changed nothing";
  EXPECT_TRUE(editor.dirty());

  // Undo and redo give the skin back bit for bit: an edit at rest puts back the frozen rows it
  // replaced instead of re-freezing them (which would sum the same coordinates in another order).
  const std::string undone = editor.undo();
  EXPECT_EQ(undone, editor.redo_name());
  EXPECT_TRUE(same_state(before, editor));
  EXPECT_EQ(editor.state().skin(), before.skin);
  editor.redo();
  EXPECT_TRUE(same_state(after, editor));
  EXPECT_EQ(editor.state().skin(), after.skin);
  editor.undo();
  EXPECT_TRUE(same_state(before, editor));
  EXPECT_EQ(editor.state().skin(), before.skin);
  EXPECT_EQ(editor.undo_depth(), depth);
}

INSTANTIATE_TEST_SUITE_P(EveryCommand, UndoRedo, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(UndoRedo, ReplacingTheDocumentSwapsMeshAndRigBack) {
  Editor editor = finger_editor();
  const Mesh rest = editor.state().mesh();
  editor.execute(replace_document("morph", scaled_finger()));
  EXPECT_EQ(editor.state().mesh().positions[5], rest.positions[5] * 1.1);
  EXPECT_EQ(editor.state().document().mesh_file, "");
  editor.undo();
  EXPECT_EQ(editor.state().mesh().positions, rest.positions);
  EXPECT_EQ(editor.state().document().mesh_file, finger_document().mesh_file);
}

TEST(UndoRedo, NewEditClearsRedoAndDepthIsUnlimited) {
  Editor editor = finger_editor();
  for (int k = 0; k < 300; ++k) editor.execute(set_joint_angle("pip", "flex", k % 90 + 1));
  EXPECT_EQ(editor.undo_depth(), 300u);
  for (int k = 0; k < 10; ++k) editor.undo();
  EXPECT_EQ(editor.redo_depth(), 10u);
  editor.execute(set_joint_angle("mcp", "flex", 5));
  EXPECT_EQ(editor.redo_depth(), 0u);
  EXPECT_EQ(editor.undo_depth(), 291u);
}

TEST(UndoRedo, AnEditThatChangesNothingLeavesNoStep) {
  Editor editor = finger_editor();
  editor.execute(set_joint_angle("pip", "flex", 0));
  EXPECT_EQ(editor.undo_depth(), 0u);
  EXPECT_FALSE(editor.dirty());
}

TEST(UndoRedo, UndoingBackToTheSavedStateIsNotDirty) {
  Editor editor = finger_editor();
  editor.execute(set_joint_angle("pip", "flex", 30));
  EXPECT_TRUE(editor.dirty());
  editor.undo();
  EXPECT_FALSE(editor.dirty());
  editor.redo();
  EXPECT_TRUE(editor.dirty());
}

}  // namespace
}  // namespace handrig::editor
