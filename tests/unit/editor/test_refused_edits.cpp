// Impossible edits are refused with a message that says why, and change nothing: the rig, the
// skin (bit for bit), the selection and the history stay as they were.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "dffd/error.h"
#include "editor/joint_commands.h"
#include "editor/point_commands.h"
#include "editor/pose_commands.h"
#include "editor/rig_commands.h"
#include "editor/wrinkle_commands.h"
#include "editor_fixture.h"

namespace handrig::editor {
namespace {

using ::testing::HasSubstr;
using testing::finger_editor;
using testing::snapshot;

struct Refusal {
  std::string name;
  std::function<void(Editor&)> setup;
  std::function<void(Editor&)> attempt;
  std::string message;  ///< a part of the message
};

void PrintTo(const Refusal& r, std::ostream* out) { *out << r.name; }

void nothing(Editor&) {}
void bent(Editor& e) { e.execute(set_joint_angle("pip", "flex", 60)); }

std::vector<Refusal> refusals() {
  return {
      {"AxisPointOutsideItsWrinkle", bent, [](Editor& e) { e.execute(set_axis_points("pip", 169, 161)); },
       "axis point 169 is not on the line of wrinkle pip"},
      {"JointCycle", bent, [](Editor& e) { e.execute(set_joint_parent("mcp", "pip")); }, "would form a cycle"},
      {"OwnParent", nothing, [](Editor& e) { e.execute(set_joint_parent("pip", "pip")); }, "cannot be its own parent"},
      {"PickOnNothing", bent, [](Editor& e) { e.pick({1, 1}); }, "hits nothing"},
      {"SpawnOnATakenVertex", nothing,
       [](Editor& e) {
         // A triangle at vertex 113 (constraint point 130 sits there), picked next to that corner.
         const auto& tris = e.state().mesh().triangles;
         for (std::size_t t = 0; t < tris.size(); ++t)
           for (int k = 0; k < 3; ++k)
             if (tris[t][k] == 113) {
               SkinPick pick{static_cast<int>(t), {0.1, 0.1, 0.1}};
               pick.barycentric[k] = 0.8;
               e.execute(spawn_point(PointKind::Constraint, pick));
             }
       },
       "vertex 113 already holds constraint point 130"},
      {"SpawnOnNoTriangle", nothing, [](Editor& e) { e.execute(spawn_point(PointKind::Standard, {5000, {1, 0, 0}})); }, "triangle 5000 does not exist"},
      {"DeleteAxisPoint", nothing, [](Editor& e) { e.execute(delete_points({130})); }, "is an axis point of wrinkle mcp"},
      {"DeleteUnknownPoint", nothing, [](Editor& e) { e.execute(delete_points({9999})); }, "control point 9999 does not exist"},
      {"DeleteNothingSelected", nothing, [](Editor& e) { e.execute(delete_points({})); }, "select control points first"},
      {"MoveOntoAnotherPoint", bent,
       [](Editor& e) { e.execute(move_points({{170, e.state().rig().points[*e.state().rig().point_index(171)].position}})); },
       "control point 171 is already at"},
      {"MoveToInfinity", nothing, [](Editor& e) { e.execute(move_points({{170, {INFINITY, 0, 0}}})); }, "not finite"},
      {"InflationPointChangesKind", nothing, [](Editor& e) { e.execute(set_point_kind({218}, PointKind::Standard)); },
       "is the inflation point of wrinkle pip"},
      {"NegativeWeight", nothing, [](Editor& e) { e.execute(set_point_weight({170}, -1)); }, "greater than 0"},
      // Numbers outside the one rule of dffd/number_limits.h, which a saved rig could not be read back with.
      {"MoveFarOut", nothing, [](Editor& e) { e.execute(move_points({{170, {1e300, 0, 0}}})); }, "beyond the limit of 1e12"},
      {"HugeWeight", nothing, [](Editor& e) { e.execute(set_point_weight({170}, 1e308)); }, "beyond the limit of 1e12"},
      {"TinyWeight", nothing, [](Editor& e) { e.execute(set_point_weight({170}, 1e-300)); }, "at least 1e-12"},
      {"JointCentreFarOut", nothing, [](Editor& e) { e.execute(move_joint_center("pip", {0, -1e308, 0})); },
       "joint pip: the centre: beyond the limit of 1e12"},
      {"AngleFarOut", nothing, [](Editor& e) { e.execute(set_joint_angle("pip", "flex", 1e300)); }, "pip.flex: the angle: beyond"},
      {"CurveWeightFarOut", nothing, [](Editor& e) { e.execute(set_inflation_curve("pip", {{0, 1}, {90, 1e200}})); },
       "beyond the limit of 1e12"},
      {"DuplicateWrinkleName", nothing, [](Editor& e) { e.execute(create_wrinkle("pip", "pip", std::nullopt, {169, 170})); },
       "already called \"pip\""},
      {"WrinkleOfOnePoint", nothing, [](Editor& e) { e.execute(create_wrinkle("w", "pip", std::nullopt, {169})); }, "at least 2"},
      {"WrinkleAtNoJoint", nothing, [](Editor& e) { e.execute(create_wrinkle("w", "dip", std::nullopt, {169, 170})); },
       "no joint is called \"dip\""},
      {"WrinkleOfNoDof", nothing, [](Editor& e) { e.execute(create_wrinkle("w", "pip", "abduct", {169, 170})); }, "has no DOF"},
      {"AxisPointToInfluenced", nothing, [](Editor& e) { e.execute(add_to_wrinkle("pip", WrinkleRole::influenced, {161})); },
       "is an axis point"},
      {"RemoveWhatIsNotThere", nothing, [](Editor& e) { e.execute(remove_from_wrinkle("pip", WrinkleRole::line, {100})); },
       "none of the selected points"},
      {"AxisFromCycle", [](Editor& e) { e.execute(set_axis_from("pip", "mcp")); },
       [](Editor& e) { e.execute(set_axis_from("mcp", "pip")); }, "would form a cycle"},
      {"DeleteAxisSource", [](Editor& e) { e.execute(set_axis_from("pip", "mcp")); }, [](Editor& e) { e.execute(delete_wrinkle("mcp")); },
       "takes its axis from mcp"},
      {"StandardAsInflationPoint", nothing, [](Editor& e) { e.execute(set_inflation_point("pip", 170)); }, "not an inflation point"},
      {"CurveNotIncreasing", nothing, [](Editor& e) { e.execute(set_inflation_curve("pip", {{0, 1}, {0, 2}})); }, "must increase"},
      {"CurveWithoutPoint", nothing, [](Editor& e) { e.execute(set_inflation_curve("mcp", {{0, 1}})); }, "has no inflation point"},
      {"CloseTwoPoints", [](Editor& e) { e.execute(create_wrinkle("w", "pip", std::nullopt, {169, 170})); },
       [](Editor& e) { e.execute(set_wrinkle_closed("w", true)); }, "at least 3 points"},
      {"RemoveUsedJoint", nothing, [](Editor& e) { e.execute(remove_joint("pip")); }, "wrinkle pip is at joint pip"},
      {"RenameToTakenName", nothing, [](Editor& e) { e.execute(rename_joint("pip", "mcp")); }, "already called \"mcp\""},
      {"AddJointTwice", nothing, [](Editor& e) { e.execute(add_joint("pip", "mcp", {0, 1, 0})); }, "already called \"pip\""},
      {"PoseUnknownDof", nothing, [](Editor& e) { e.execute(set_joint_angle("pip", "abduct", 10)); }, "has no DOF \"abduct\""},
      {"PoseWithAnUnknownJoint", bent, [](Editor& e) { e.execute(set_pose({{"pip", {{"flex", 10}}}, {"wrist", {{"flex", 5}}}})); },
       "wrist"},
      {"DegreeTwo", nothing, [](Editor& e) { e.execute(set_degree(2)); }, "1 or 3"},
      {"AutorigWithoutTheHandsJoints", nothing, [](Editor& e) { e.execute(autorig_command()); },
       "autorig: the skeleton has no joint"},
      {"MorphUnknownParameter", nothing, [](Editor& e) { e.execute(morph_command({{"nose_length", 2}})); },
       "morphology: unknown parameter \"nose_length\""},
      {"NothingToUndo", nothing, [](Editor& e) { e.undo(); }, "nothing to undo"},
      {"NothingToRedo", bent, [](Editor& e) { e.redo(); }, "nothing to redo"},
  };
}

class Refused : public ::testing::TestWithParam<Refusal> {};

TEST_P(Refused, WithAMessageAndNoChange) {
  Editor editor = finger_editor();
  GetParam().setup(editor);
  editor.select_points({170, 161});
  const testing::Snapshot before = snapshot(editor);
  const std::size_t undo = editor.undo_depth(), redo = editor.redo_depth();
  const bool dirty = editor.dirty();
  try {
    GetParam().attempt(editor);
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(GetParam().message));
  }
  EXPECT_TRUE(editor.state().rig() == before.rig);
  EXPECT_EQ(editor.state().skin(), before.skin);
  EXPECT_EQ(editor.state().selection, before.selection);
  EXPECT_EQ(editor.undo_depth(), undo);
  EXPECT_EQ(editor.redo_depth(), redo);
  EXPECT_EQ(editor.dirty(), dirty);
}

INSTANTIATE_TEST_SUITE_P(ImpossibleEdits, Refused, ::testing::ValuesIn(refusals()),
                         [](const ::testing::TestParamInfo<Refusal>& info) { return info.param.name; });

TEST(Refused, AFailedFreezeLeavesTheDeformerAsItWas) {
  // Deleting all but four points that lie in one plane: DFFD cannot freeze that.
  Editor editor = finger_editor();
  std::vector<int> ids;
  for (const RigPoint& p : editor.state().rig().points) ids.push_back(p.id);
  const testing::Snapshot before = snapshot(editor);
  const std::vector<int> keep{130, 131, 132, 133};  // the mcp ring: all at y = 2
  std::vector<int> gone;
  for (const int id : ids)
    if (std::find(keep.begin(), keep.end(), id) == keep.end()) gone.push_back(id);
  // The axis points of mcp and pip must stay: take the wrinkles away first.
  editor.execute(delete_wrinkle("pip"));
  editor.execute(delete_wrinkle("mcp"));
  const testing::Snapshot ready = snapshot(editor);
  EXPECT_THROW(editor.execute(delete_points(gone)), InputError);
  EXPECT_TRUE(editor.state().rig() == ready.rig);
  EXPECT_EQ(editor.state().skin(), ready.skin);
  editor.undo();
  editor.undo();
  EXPECT_TRUE(testing::same_state(before, editor));
}

}  // namespace
}  // namespace handrig::editor
