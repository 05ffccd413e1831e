// What a rigger tripped over (issue 19), on the editor layer: a wrinkle's line reordered as one
// undo step; angles from the window's float sliders saved without float noise.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dffd/error.h"
#include "editor/pose_commands.h"
#include "editor/shown_angle.h"
#include "editor/wrinkle_commands.h"
#include "editor_fixture.h"
#include "rig/rig_file.h"

namespace handrig::editor {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::finger_editor;

const Wrinkle& wrinkle_named(const Editor& editor, const std::string& name) {
  for (const Wrinkle& w : editor.state().rig().wrinkles)
    if (w.name == name) return w;
  throw std::runtime_error("no wrinkle " + name);
}

TEST(WrinkleLineOrder, APointMovesToAnotherPlaceTheOthersKeepTheirOrder) {
  Editor editor = finger_editor();
  const std::vector<int> line = wrinkle_named(editor, "pip").wrinkle_points;
  ASSERT_GE(line.size(), 3u);
  const testing::Snapshot before = testing::snapshot(editor);
  editor.execute(move_in_wrinkle_line("pip", line.back(), 0));
  std::vector<int> expected = line;
  expected.pop_back();
  expected.insert(expected.begin(), line.back());
  EXPECT_EQ(wrinkle_named(editor, "pip").wrinkle_points, expected);
  editor.execute(move_in_wrinkle_line("pip", line.back(), static_cast<int>(line.size()) - 1));
  EXPECT_EQ(wrinkle_named(editor, "pip").wrinkle_points, line);
  editor.undo();
  editor.undo();
  EXPECT_TRUE(testing::same_state(before, editor));
}

TEST(WrinkleLineOrder, RefusedForAPointOffTheLineOrAPlaceOutsideIt) {
  Editor editor = finger_editor();
  const std::vector<int> line = wrinkle_named(editor, "pip").wrinkle_points;
  const std::vector<int> mcp_line = wrinkle_named(editor, "mcp").wrinkle_points;
  const testing::Snapshot before = testing::snapshot(editor);
  try {
    editor.execute(move_in_wrinkle_line("pip", mcp_line[0], 0));
    ADD_FAILURE() << "a point off the line moved";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is not on the line of wrinkle pip"));
  }
  EXPECT_THROW(editor.execute(move_in_wrinkle_line("pip", line[0], static_cast<int>(line.size()))), InputError);
  EXPECT_THROW(editor.execute(move_in_wrinkle_line("pip", line[0], -1)), InputError);
  EXPECT_TRUE(testing::same_state(before, editor));
  EXPECT_FALSE(editor.can_undo());
}

TEST(ShownAngle, RoundsToTheTenthTheSliderShows) {
  EXPECT_EQ(shown_angle(static_cast<float>(45.8)), 45.8);
  EXPECT_EQ(shown_angle(static_cast<float>(-12.3)), -12.3);
  EXPECT_EQ(shown_angle(90.04), 90.0);
  EXPECT_EQ(shown_angle(0.05), 0.1);
}

TEST(ShownAngle, ASliderAngleIsSavedAsItsDecimal) {
  Editor editor = finger_editor();
  const float slider = 45.8f;  // what ImGui's SliderFloat hands over
  editor.execute(set_joint_angle("pip", "flex", shown_angle(slider)));
  const std::string text = rig_text(editor.state().rig());
  EXPECT_THAT(text, HasSubstr("45.8"));
  EXPECT_THAT(text, Not(HasSubstr("45.79999")));
  // Without the rounding the float's noise reaches the file: the test sees the difference.
  Editor raw = finger_editor();
  raw.execute(set_joint_angle("pip", "flex", slider));
  EXPECT_THAT(rig_text(raw.state().rig()), HasSubstr("45.79999"));
}

}  // namespace
}  // namespace handrig::editor
