// 1000 random command sequences on the one-finger rig, each undone to the start: the rig and the
// skin come back bit for bit; every 10th sequence is also redone to its end and undone again.
// Commands are drawn from every kind the editor has, with random (often impossible) arguments:
// refused ones must change nothing.
#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "dffd/error.h"
#include "editor/joint_commands.h"
#include "editor/point_commands.h"
#include "editor/pose_commands.h"
#include "editor/rig_commands.h"
#include "editor/view_drag.h"
#include "editor/wrinkle_commands.h"
#include "editor_fixture.h"

namespace handrig::editor {
namespace {

using testing::finger_editor;
using testing::same_state;
using testing::snapshot;

class RandomCommands {
 public:
  explicit RandomCommands(unsigned seed) : rng_(seed) {}

  std::unique_ptr<Command> next(const Editor& editor) {
    const EditorState& s = editor.state();
    const Rig& rig = s.rig();
    switch (pick(0, 21)) {
      case 0:
      case 1: {
        const PointKind kind = pick(0, 2) == 0 ? PointKind::Constraint : PointKind::Standard;
        return spawn_point(kind, random_pick(s));
      }
      case 2: return spawn_point(PointKind::Inflation, random_pick(s), 0.1);
      case 3: return delete_points(some_points(rig, 1, 2));
      case 4:
      case 5: {
        std::vector<std::pair<int, glm::dvec3>> targets;
        for (const int id : some_points(rig, 1, 3))
          targets.emplace_back(id, rig.points[*rig.point_index(id)].position + glm::dvec3{real(-0.05, 0.05), real(-0.05, 0.05), real(-0.05, 0.05)});
        return move_points(targets);
      }
      case 6: return move_points(dragged_points(s, some_points(rig, 1, 2), real(-5, 5), real(-5, 5)));
      case 7: return set_point_kind(some_points(rig, 1, 2), static_cast<PointKind>(pick(0, 2)));
      case 8: return set_point_weight(some_points(rig, 1, 2), real(0.5, 3));
      case 9: return create_wrinkle(numbered("w"), joint_name(rig), std::nullopt, some_points(rig, 2, 4));
      case 10: return add_to_wrinkle(wrinkle_name(rig), pick(0, 1) ? WrinkleRole::line : WrinkleRole::influenced, some_points(rig, 1, 3));
      case 11:
        return remove_from_wrinkle(wrinkle_name(rig), pick(0, 1) ? WrinkleRole::line : WrinkleRole::influenced, some_points(rig, 1, 3));
      case 12: {
        const std::string name = wrinkle_name(rig);
        const auto w = rig.wrinkle_index(name);
        if (!w || rig.wrinkles[*w].wrinkle_points.size() < 2) return set_axis_from(name, wrinkle_name(rig));
        const std::vector<int>& line = rig.wrinkles[*w].wrinkle_points;
        return set_axis_points(name, line[pick(0, line.size() - 1)], line[pick(0, line.size() - 1)]);
      }
      case 13: return pick(0, 1) ? set_inflation_point(wrinkle_name(rig), point_of_kind(rig, PointKind::Inflation))
                                 : set_inflation_curve(wrinkle_name(rig), {{0, 1}, {real(10, 100), real(1, 5)}});
      case 14: return pick(0, 1) ? set_wrinkle_closed(wrinkle_name(rig), pick(0, 1)) : delete_wrinkle(wrinkle_name(rig));
      case 15: return add_joint(numbered("j"), joint_name(rig), {real(-1, 1), real(0, 9), real(-1, 1)});
      case 16: return pick(0, 1) ? remove_joint(joint_name(rig)) : rename_joint(joint_name(rig), numbered("j"));
      case 17: return pick(0, 1) ? set_joint_parent(joint_name(rig), joint_name(rig)) : set_joint_parent(joint_name(rig), std::nullopt);
      case 18: return pick(0, 1) ? move_joint_center(joint_name(rig), {real(-0.5, 0.5), real(0, 9), real(-0.5, 0.5)}) : fit_skeleton();
      case 19:
      case 20: {
        const int j = pick(0, rig.skeleton.size() - 1);
        const Joint& joint = rig.skeleton.joint(j);
        return pick(0, 5) ? set_joint_angle(joint.name, joint.dofs[pick(0, joint.dofs.size() - 1)].name, real(-30, 120)) : rest_pose();
      }
      default: return pick(0, 9) == 0 ? set_degree(pick(0, 1) ? 1 : 3) : set_joint_angle("pip", "flex", real(0, 110));
    }
  }

 private:
  /// PREFIX0..PREFIX3: names that exist about half of the time.
  std::string numbered(const char* prefix) {
    std::string name = prefix;
    name += std::to_string(pick(0, 3));
    return name;
  }
  int pick(std::size_t lo, std::size_t hi) { return std::uniform_int_distribution<int>(static_cast<int>(lo), static_cast<int>(hi))(rng_); }
  double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  SkinPick random_pick(const EditorState& s) {
    const double a = real(0, 1), b = real(0, 1 - a);
    return {pick(0, s.mesh().face_count() - 1), {a, b, 1 - a - b}};
  }
  std::vector<int> some_points(const Rig& rig, int lo, int hi) {
    std::vector<int> ids;
    const int n = pick(lo, hi);
    for (int k = 0; k < n; ++k) ids.push_back(rig.points[pick(0, rig.points.size() - 1)].id);
    return ids;
  }
  std::optional<int> point_of_kind(const Rig& rig, PointKind kind) {
    for (int tries = 0; tries < 40; ++tries) {
      const RigPoint& p = rig.points[pick(0, rig.points.size() - 1)];
      if (p.kind == kind) return p.id;
    }
    return std::nullopt;
  }
  std::string wrinkle_name(const Rig& rig) {
    if (rig.wrinkles.empty() || pick(0, 5) == 0) return numbered("w");
    return rig.wrinkles[pick(0, rig.wrinkles.size() - 1)].name;
  }
  std::string joint_name(const Rig& rig) { return rig.skeleton.joint(pick(0, rig.skeleton.size() - 1)).name; }

  std::mt19937 rng_;
};

TEST(RandomSequences, UndoingEverySequenceGoesBackToTheStart) {
  const auto start_time = std::chrono::steady_clock::now();
  Editor editor = finger_editor();
  const testing::Snapshot start = snapshot(editor);
  RandomCommands commands(20240607);
  int applied = 0, refused = 0;
  for (int sequence = 0; sequence < 1000; ++sequence) {
    const int length = 1 + sequence % 4;
    for (int k = 0; k < length; ++k) {
      const testing::Snapshot before = snapshot(editor);
      const std::size_t depth = editor.undo_depth();
      try {
        editor.execute(commands.next(editor));
        ++applied;
      } catch (const InputError&) {
        ++refused;
        ASSERT_TRUE(editor.state().rig() == before.rig) << "sequence " << sequence << ": a refused edit changed the rig";
        ASSERT_EQ(editor.state().skin(), before.skin) << "sequence " << sequence;
        ASSERT_EQ(editor.undo_depth(), depth);
      }
    }
    const testing::Snapshot end = snapshot(editor);
    const std::size_t steps = editor.undo_depth();
    while (editor.can_undo()) editor.undo();
    ASSERT_TRUE(same_state(start, editor)) << "sequence " << sequence;
    ASSERT_EQ(editor.state().skin(), start.skin) << "sequence " << sequence;
    ASSERT_FALSE(editor.dirty());
    if (sequence % 10 == 0) {
      for (std::size_t k = 0; k < steps; ++k) editor.redo();
      ASSERT_TRUE(same_state(end, editor)) << "sequence " << sequence << " redone";
      ASSERT_EQ(editor.state().skin(), end.skin) << "sequence " << sequence << " redone";
      while (editor.can_undo()) editor.undo();
      ASSERT_TRUE(same_state(start, editor)) << "sequence " << sequence << " undone again";
      ASSERT_EQ(editor.state().skin(), start.skin) << "sequence " << sequence << " undone again";
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  std::printf("%d commands applied, %d refused, %.2f s\n", applied, refused, seconds);
  EXPECT_GT(applied, 1500);
  EXPECT_GT(refused, 100);
}

}  // namespace
}  // namespace handrig::editor
