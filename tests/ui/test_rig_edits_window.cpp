// Fixes 7, 8 and 9 of issue 19 in the real window: Edit > Auto-rig asks before replacing
// hand-made wrinkles and the pose (Cancel keeps them, Replace replaces them); a wrinkle's line is
// reordered with the arrows of Properties > Wrinkle > line order; an angle typed as 45.8 is saved
// as 45.8, not as the float's 45.79999923706055. The widgets are found where the editor's own
// panels put them (ShadowPanels, which follows the clicks).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "rig/rig_file.h"
#include "shadow_item_rect.h"
#include "shadow_panels.h"
#include "window_test.h"

namespace handrig::ui_test {
namespace {

/// Clicks at the centre of `at` in the editor and the shadow.
void click_both(EditorProcess& editor, ShadowPanels& shadow, ImVec2 at) {
  editor.click(static_cast<int>(at.x), static_cast<int>(at.y));
  shadow.click(at);
}

std::optional<ImVec2> centre(ShadowPanels& shadow, const char* window, ImGuiID id) {
  const auto r = item_rect(shadow, window, id);
  if (!r) return std::nullopt;
  return ImVec2{r->centre_x(), r->centre_y()};
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class RigEditsWindow : public FingerWindowTest {};

TEST_F(RigEditsWindow, AutoRigAsksBeforeReplacingHandMadeWrinklesAndThePose) {
  // The bundled hand, one wrinkle renamed (made by hand) and posed.
  const std::string source = std::string(HANDRIG_SOURCE_DIR) + "/assets/";
  std::filesystem::copy_file(source + "hand.obj", dir_ / "hand.obj");
  Rig rig = load_rig(source + "hand.rig.json").rig;
  ASSERT_FALSE(rig.wrinkles.empty());
  const std::string hand_made = rig.wrinkles.back().name + "_by_hand";
  rig.wrinkles.back().name = hand_made;
  rig.pose = PoseAngles{{"index_pip", {{"flex", 40}}}};
  const std::string rig_path = path("hand.rig.json");
  save_rig(rig_path, rig);

  EditorProcess editor(rig_path, kWidth, kHeight, path("editor.log"));
  ShadowPanels shadow(rig_path, kWidth, kHeight, true);
  const auto open_autorig = [&] {
    const auto menu = centre(shadow, "##MainMenuBar", id_in("##MainMenuBar", {"##menubar", "Edit"}));
    ASSERT_TRUE(menu);
    click_both(editor, shadow, *menu);
    const auto item = shadow.find("##Menu_00", "Auto-rig the mesh");
    ASSERT_TRUE(item) << "no Auto-rig in the Edit menu";
    editor.click(static_cast<int>(item->x), static_cast<int>(item->y));
    shadow.click(*item);  // the shadow asks too (its answer is only clicked in the editor)
    for (int k = 0; k < 3; ++k) shadow.frame({-1, -1}, false);  // a modal sizes itself over its first frames
  };
  open_autorig();
  const auto cancel = shadow.find("Are you sure?", "Cancel (Esc)");
  ASSERT_TRUE(cancel) << "Auto-rig asked nothing";
  keep_shot(editor.screenshot(), "autorig-asks");
  click_both(editor, shadow, *cancel);
  std::this_thread::sleep_for(std::chrono::seconds(2));  // nothing must happen
  EXPECT_FALSE(editor.title().ends_with(" *")) << "Cancel changed the rig";
  const auto saved = [&] {
    const auto before = std::filesystem::last_write_time(rig_path);
    editor.key("ctrl+s");
    EXPECT_TRUE(wait_until([&] { return std::filesystem::last_write_time(rig_path) != before; })) << "Ctrl+S wrote nothing";
    return load_rig(rig_path).rig;
  };
  {
    const Rig kept = saved();
    EXPECT_TRUE(kept.wrinkle_index(hand_made)) << "Cancel lost the hand-made wrinkle";
    ASSERT_TRUE(kept.pose && kept.pose->count("index_pip"));
    EXPECT_EQ(kept.pose->at("index_pip").at("flex"), 40) << "Cancel lost the pose";
  }

  open_autorig();
  const auto replace = shadow.find("Are you sure?", "Replace (Enter)");
  ASSERT_TRUE(replace) << "Auto-rig asked nothing the second time";
  editor.click(static_cast<int>(replace->x), static_cast<int>(replace->y));
  ASSERT_TRUE(wait_until([&] { return editor.title().ends_with(" *"); }, std::chrono::seconds(300))) << "Replace did not auto-rig";
  keep_shot(editor.screenshot(), "autorig-replaced");
  const Rig replaced = saved();
  EXPECT_FALSE(replaced.wrinkle_index(hand_made)) << "the hand-made wrinkle is still there";
  EXPECT_FALSE(replaced.wrinkles.empty());
  if (replaced.pose) {
    for (const auto& [joint, dofs] : *replaced.pose)
      for (const auto& [dof, degrees] : dofs) EXPECT_EQ(degrees, 0) << joint << "." << dof << ": the pose was kept";
  }
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(), 0);
}

TEST_F(RigEditsWindow, AWrinklesLineIsReorderedWithItsArrows) {
  auto editor = start();
  ShadowPanels shadow(rig_, kWidth, kHeight, true);
  const Rig& rig = shadow.workspace().state().rig();
  const Wrinkle pip = rig.wrinkles[*rig.wrinkle_index("pip")];
  ASSERT_GE(pip.wrinkle_points.size(), 3u);
  const auto wrinkle = centre(shadow, "Outliner", outliner_wrinkle_row(pip.name));
  ASSERT_TRUE(wrinkle) << "no row of pip in the Outliner";
  click_both(*editor, shadow, *wrinkle);
  const auto tree = shadow.find("Properties", "line order");
  ASSERT_TRUE(tree) << "no line order in Properties > Wrinkle";
  click_both(*editor, shadow, *tree);
  // The first point one down, then the third one up.
  const auto down = centre(shadow, "Properties", id_in("Properties", {"line order", 0, "down"}));
  ASSERT_TRUE(down) << "no down arrow on the line's first point";
  click_both(*editor, shadow, *down);
  const auto up = centre(shadow, "Properties", id_in("Properties", {"line order", 2, "up"}));
  ASSERT_TRUE(up) << "no up arrow on the line's third point";
  click_both(*editor, shadow, *up);
  keep_shot(editor->screenshot(), "wrinkle-line-reordered");
  save(*editor);
  std::vector<int> expected = pip.wrinkle_points;
  std::swap(expected[0], expected[1]);
  std::swap(expected[2], expected[1]);
  const Rig saved = load_rig(rig_).rig;
  EXPECT_EQ(saved.wrinkles[*saved.wrinkle_index("pip")].wrinkle_points, expected);
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(RigEditsWindow, AnAngleTypedAs45Point8IsSavedAs45Point8) {
  auto editor = start();
  ShadowPanels shadow(rig_, kWidth, kHeight, true);
  const auto pip = centre(shadow, "Outliner", id_in("Outliner", {"mcp", "pip"}));
  ASSERT_TRUE(pip);
  click_both(*editor, shadow, *pip);
  const auto flex = shadow.find("Properties", "flex");
  ASSERT_TRUE(flex) << "no flex slider for the selected joint";
  editor->click(static_cast<int>(flex->x), static_cast<int>(flex->y), "ctrl");
  editor->type("45.8");
  editor->key("Return");
  ASSERT_TRUE(wait_until([&] { return editor->title().ends_with(" *"); })) << "the typed angle changed nothing";
  save(*editor);
  const std::string text = text_of(rig_);
  EXPECT_NE(text.find("45.8"), std::string::npos);
  EXPECT_EQ(text.find("45.799"), std::string::npos) << "float noise in the saved angle";
  const Rig saved = load_rig(rig_).rig;
  ASSERT_TRUE(saved.pose && saved.pose->count("pip"));
  EXPECT_EQ(saved.pose->at("pip").at("flex"), 45.8);
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

}  // namespace
}  // namespace handrig::ui_test
