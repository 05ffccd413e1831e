// The editor's posed skin comes from its LiveDeformer's grouped evaluator, kept in step with every
// edit: after random sequences of local edits (spawns, moves, deletions, kind and weight changes,
// wrinkle membership, joint angles, undo and redo) on the one-finger rig, the grouped state equals
// a fresh GroupedDeformer freeze of the editor's Deformer bit for bit, the grouped path is the one
// taken, and the skin equals Deformer::deform's to float rounding.
#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

#include "dffd/error.h"
#include "editor/point_commands.h"
#include "editor/pose_commands.h"
#include "editor/wrinkle_commands.h"
#include "editor_fixture.h"
#include "rig/point_groups.h"
#include "rig/posing.h"

namespace handrig::editor {
namespace {

using testing::finger_editor;

/// The rig's groups by the editor's Deformer control index.
std::vector<int> groups_by_control(const EditorState& s, int& count) {
  const Rig& rig = s.rig();
  const PointGroups groups = group_points(assign_point_motions(rig));
  std::vector<int> out(s.deformer().deformer().control_count());
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = groups.group_of_point[*rig.point_index(s.deformer().id_of_control(static_cast<int>(k)))];
  count = static_cast<int>(groups.motion.size());
  return out;
}

/// The editor's control pose in the Deformer's control order.
ControlPose deformer_pose(const EditorState& s) {
  const Rig& rig = s.rig();
  const ControlPose& pose = s.control_pose();
  ControlPose out;
  const std::size_t n = rig.points.size();
  out.positions.resize(n), out.jacobians.resize(n), out.weights.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int k = s.deformer().control_of_id(rig.points[i].id);
    out.positions[k] = pose.positions[i];
    out.jacobians[k] = pose.jacobians[i];
    out.weights[k] = pose.weights.empty() ? rig.points[i].weight : pose.weights[i];
  }
  return out;
}

TEST(GroupedSkin, AfterRandomLocalEditsEqualsAFreshFreezeAndTheDeformer) {
  Editor editor = finger_editor();
  std::mt19937 rng(20261217);
  const auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const auto real = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const auto some_point = [&](const Rig& rig) { return rig.points[pick(0, static_cast<int>(rig.points.size()) - 1)].id; };
  int grouped = 0, checked = 0;
  for (int step = 0; step < 120; ++step) {
    const EditorState& s = editor.state();
    const Rig& rig = s.rig();
    try {
      switch (pick(0, 9)) {
        case 0: {
          const double a = real(0, 1), b = real(0, 1 - a);
          editor.execute(spawn_point(pick(0, 2) ? PointKind::Standard : PointKind::Constraint,
                                     {pick(0, static_cast<int>(s.mesh().face_count()) - 1), {a, b, 1 - a - b}}));
          break;
        }
        case 1: editor.execute(delete_points({some_point(rig)})); break;
        case 2:
        case 3: {
          const int id = some_point(rig);
          editor.execute(move_points(
              {{id, rig.points[*rig.point_index(id)].position + glm::dvec3{real(-0.1, 0.1), real(-0.1, 0.1), real(-0.1, 0.1)}}}));
          break;
        }
        case 4: editor.execute(set_point_kind({some_point(rig)}, static_cast<PointKind>(pick(0, 2)))); break;
        case 5: editor.execute(set_point_weight({some_point(rig)}, real(0.5, 3))); break;
        case 6:
          if (!rig.wrinkles.empty()) {
            const std::string& w = rig.wrinkles[pick(0, static_cast<int>(rig.wrinkles.size()) - 1)].name;
            const WrinkleRole role = pick(0, 1) ? WrinkleRole::line : WrinkleRole::influenced;
            editor.execute(pick(0, 1) ? add_to_wrinkle(w, role, {some_point(rig)}) : remove_from_wrinkle(w, role, {some_point(rig)}));
          }
          break;
        case 7: editor.execute(set_joint_angle(pick(0, 1) ? "pip" : "mcp", "flex", real(0, 90))); break;
        case 8:
          if (editor.can_undo()) editor.undo();
          break;
        default:
          if (editor.can_redo()) editor.redo();
      }
    } catch (const InputError&) {
      continue;  // refused: nothing changed
    }
    const LiveDeformer& live = editor.state().deformer();
    int count = 0;
    const std::vector<int> groups = groups_by_control(editor.state(), count);
    ASSERT_TRUE(live.grouped() == GroupedDeformer(live.deformer(), groups, count)) << "step " << step;
    const ControlPose pose = deformer_pose(editor.state());
    grouped += live.grouped().motions_of(live.deformer(), pose).has_value();
    std::vector<glm::dvec3> expected = live.deformer().deform(pose);
    close_seams(weld_equal_positions(editor.state().mesh().positions), expected);
    EXPECT_LE(testing::skin_difference(editor.state().skin(), expected), 1e-6) << "step " << step;
    ++checked;
  }
  EXPECT_GT(checked, 60);
  EXPECT_EQ(grouped, checked);  // a posed rig moves its groups rigidly
}

}  // namespace
}  // namespace handrig::editor
