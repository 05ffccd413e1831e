// What a wrinkle moves (the influence display's heat map): the skin's motion when the wrinkle's
// DOF turns by the test angle, against the skin the editor itself shows at that angle.
#include <gtest/gtest.h>

#include <algorithm>

#include "editor/pose_commands.h"
#include "editor/wrinkle_influence.h"
#include "editor_fixture.h"

namespace handrig::editor {
namespace {

using testing::finger_editor;

/// |skin at `to` - skin at `from`| per vertex, both as the editor poses pip.flex.
std::vector<double> motion_between(double from, double to) {
  Editor editor = finger_editor();
  editor.execute(set_joint_angle("pip", "flex", from));
  const std::vector<glm::dvec3> a = editor.state().skin();
  editor.execute(set_joint_angle("pip", "flex", to));
  const std::vector<glm::dvec3>& b = editor.state().skin();
  std::vector<double> out;
  for (std::size_t v = 0; v < a.size(); ++v) out.push_back(glm::distance(a[v], b[v]));
  return out;
}

TEST(WrinkleInfluence, TheMotionIsTheSkinsWhenTheWrinklesDofTurnsByTheTestAngle) {
  Editor editor = finger_editor();
  editor.execute(set_joint_angle("pip", "flex", 30));
  const std::vector<double> motion = wrinkle_motion(editor.state(), "pip");
  const std::vector<double> expected = motion_between(30, 30 + kInfluenceTestDegrees);
  ASSERT_EQ(motion.size(), expected.size());
  for (std::size_t v = 0; v < motion.size(); ++v) EXPECT_NEAR(motion[v], expected[v], 1e-9) << "vertex " << v;
  // The tip moves, the base below mcp does not.
  const auto& rest = editor.state().mesh().positions;
  double base = 0, tip = 0;
  for (std::size_t v = 0; v < rest.size(); ++v) {
    if (rest[v].y < 1.0) base = std::max(base, motion[v]);
    if (rest[v].y > 7.0) tip = std::max(tip, motion[v]);
  }
  EXPECT_EQ(base, 0);
  EXPECT_GT(tip, 0.5);
}

TEST(WrinkleInfluence, NearTheUpperLimitTheDofTurnsTheOtherWay) {
  Editor editor = finger_editor();
  editor.execute(set_joint_angle("pip", "flex", 100));  // limit 110: +20 would pass it
  const std::vector<double> motion = wrinkle_motion(editor.state(), "pip");
  const std::vector<double> expected = motion_between(100, 100 - kInfluenceTestDegrees);
  for (std::size_t v = 0; v < motion.size(); ++v) EXPECT_NEAR(motion[v], expected[v], 1e-9) << "vertex " << v;
}

TEST(WrinkleInfluence, AnUnknownWrinkleIsRefusedByName) {
  Editor editor = finger_editor();
  try {
    wrinkle_motion(editor.state(), "ring_dip");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ring_dip"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace handrig::editor
