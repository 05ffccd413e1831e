// The Pose panel in the real window: a digit's slider turns its DOF, the digit's reset button puts
// only that digit back at rest (one undo step); its Mirror button (index's pose mirrored onto middle, one undo
// step) and its library (one click poses the hand as the pose file says, one undo step; with the
// blend slider at its middle, about halfway from the current pose, every DOF by one weight). The
// panel's widgets are found where the editor's own panels put them (ShadowPanels).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "rig/pose_file.h"
#include "rig/rig_file.h"
#include "support/temp_dir.h"
#include "shadow_item_rect.h"
#include "shadow_panels.h"
#include "window_test.h"

namespace handrig::ui_test {
namespace {

constexpr int kWidth = 1024, kHeight = 768;

const std::string kAssets = std::string(HANDRIG_SOURCE_DIR) + "/assets/";

/// The bundled rig and its mesh copied into the test's folder.
class BundledHandWindow : public testing::TempDirTest {
 protected:
  /// Copies the bundled hand, with `pose` as the rig's stored pose when given: the rig's path.
  std::string copy_hand(const std::optional<PoseAngles>& pose = {}) {
    std::filesystem::copy_file(kAssets + "hand.obj", dir_ / "hand.obj");
    Rig rig = load_rig(kAssets + "hand.rig.json").rig;
    if (pose) rig.pose = pose;
    save_rig(path("hand.rig.json"), rig);
    return path("hand.rig.json");
  }
};

/// Clicks the widget `id` of ImGui window `window` in the editor and in its shadow.
void click_item(EditorProcess& editor, ShadowPanels& shadow, const char* window, const char* id) {
  const auto at = shadow.find(window, id);
  ASSERT_TRUE(at) << "no " << id << " in " << window;
  editor.click(static_cast<int>(at->x), static_cast<int>(at->y));
  shadow.click(*at);
}

/// Ctrl+S, and waits until `rig_path` was rewritten.
void save(EditorProcess& editor, const std::string& rig_path) {
  const auto before = std::filesystem::last_write_time(rig_path);
  editor.key("ctrl+s");
  ASSERT_TRUE(wait_until([&] { return std::filesystem::last_write_time(rig_path) != before; })) << "Ctrl+S wrote nothing";
}

class PoseMirrorWindow : public BundledHandWindow {};
class PoseLibraryWindow : public BundledHandWindow {};

TEST_F(PoseMirrorWindow, MirrorPutsIndexsPoseOnMiddleAbductionTurnedTheOtherWay) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs these tests under xvfb-run)";
  const std::string rig_path = copy_hand(PoseAngles{{"index_mcp", {{"flex", 30}, {"abduct", 12}}}, {"index_pip", {{"flex", 40}}}});

  EditorProcess editor(rig_path, kWidth, kHeight, path("editor.log"));
  ShadowPanels shadow(rig_path, kWidth, kHeight);
  const auto click = [&](const char* window, const char* id) {
    click_item(editor, shadow, window, id);
    keep_shot(editor.screenshot(), std::string("mirror-after-") + (id[0] == '#' ? id + 2 : id));
  };
  click("Properties", "Pose");  // opens the section
  // From index to middle.
  click("Properties", "to##copy_from");
  click("##Combo_00", "index");
  click("Properties", "##copy_to");
  click("##Combo_00", "middle");
  click("Properties", "Mirror");
  ASSERT_TRUE(wait_until([&] { return editor.title().ends_with(" *"); })) << "Mirror changed nothing";
  save(editor, rig_path);
  const Rig mirrored = load_rig(rig_path).rig;
  ASSERT_TRUE(mirrored.pose);
  EXPECT_DOUBLE_EQ(mirrored.pose->at("middle_mcp").at("flex"), 30);
  EXPECT_DOUBLE_EQ(mirrored.pose->at("middle_pip").at("flex"), 40);
  EXPECT_DOUBLE_EQ(mirrored.pose->at("middle_mcp").at("abduct"), -12) << "abduction is mirrored";
  EXPECT_DOUBLE_EQ(mirrored.pose->at("index_mcp").at("abduct"), 12) << "the source digit keeps its pose";
  // One undo step takes the whole mirror back.
  editor.key("ctrl+z");
  save(editor, rig_path);
  const Rig undone = load_rig(rig_path).rig;
  EXPECT_FALSE(undone.pose->count("middle_mcp") && undone.pose->at("middle_mcp").at("abduct") != 0);
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(), 0);
}

TEST_F(PoseLibraryWindow, AClickOnFistPosesTheHandAsItsFileSaysAndCtrlZTakesItBack) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs these tests under xvfb-run)";
  const std::string rig_path = copy_hand();

  EditorProcess editor(rig_path, kWidth, kHeight, path("editor.log"));
  ShadowPanels shadow(rig_path, kWidth, kHeight);
  const auto click = [&](const char* id) { click_item(editor, shadow, "Properties", id); };
  click("Pose");  // opens the section
  click("fist");
  ASSERT_TRUE(wait_until([&] { return editor.title().ends_with(" *"); })) << "the library's fist changed nothing";
  keep_shot(editor.screenshot(), "library-fist");
  save(editor, rig_path);
  const Rig posed = load_rig(rig_path).rig;
  const PoseAngles fist = read_pose(kAssets + "poses/fist.pose.json", posed.skeleton);
  ASSERT_TRUE(posed.pose);
  for (const auto& [joint, dofs] : fist)
    for (const auto& [dof, degrees] : dofs) {
      ASSERT_TRUE(posed.pose->count(joint) && posed.pose->at(joint).count(dof)) << joint << "." << dof;
      EXPECT_DOUBLE_EQ(posed.pose->at(joint).at(dof), degrees) << joint << "." << dof;
    }
  // One undo step takes the whole pose back to rest.
  editor.key("ctrl+z");
  save(editor, rig_path);
  const Rig undone = load_rig(rig_path).rig;
  if (undone.pose) {
    for (const auto& [joint, dofs] : *undone.pose)
      for (const auto& [dof, degrees] : dofs) EXPECT_EQ(degrees, 0) << joint << "." << dof;
  }
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(), 0);
}

TEST_F(PoseLibraryWindow, WithTheBlendSliderAtItsMiddleFistTakesEveryDofTheSameWayFromRest) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs these tests under xvfb-run)";
  const std::string rig_path = copy_hand();

  EditorProcess editor(rig_path, kWidth, kHeight, path("editor.log"));
  ShadowPanels shadow(rig_path, kWidth, kHeight);
  const auto click = [&](const char* id) { click_item(editor, shadow, "Properties", id); };
  click("Pose");
  click("##blend");  // a click on a slider sets it where it was clicked: its middle
  click("fist");
  ASSERT_TRUE(wait_until([&] { return editor.title().ends_with(" *"); })) << "the library's fist changed nothing";
  keep_shot(editor.screenshot(), "library-fist-blended");
  save(editor, rig_path);
  const Rig posed = load_rig(rig_path).rig;
  const PoseAngles fist = read_pose(kAssets + "poses/fist.pose.json", posed.skeleton);
  ASSERT_TRUE(posed.pose);
  // The weight from the DOF that fist turns furthest; every other DOF at that share of its angle
  // (within the 0.1 degree the blend rounds to).
  double largest = 0, weight = 0;
  for (const auto& [joint, dofs] : fist)
    for (const auto& [dof, degrees] : dofs)
      if (std::abs(degrees) > std::abs(largest)) largest = degrees, weight = posed.pose->at(joint).at(dof) / degrees;
  EXPECT_GT(weight, 0.3) << "the slider's middle blends about halfway";
  EXPECT_LT(weight, 0.7) << "the slider's middle blends about halfway";
  for (const auto& [joint, dofs] : fist)
    for (const auto& [dof, degrees] : dofs) {
      ASSERT_TRUE(posed.pose->count(joint) && posed.pose->at(joint).count(dof)) << joint << "." << dof;
      EXPECT_NEAR(posed.pose->at(joint).at(dof), weight * degrees, 0.1 + 0.05 * std::abs(degrees) / std::abs(largest))
          << joint << "." << dof;
    }
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(), 0);
}

class PoseSlidersWindow : public BundledHandWindow {};

TEST_F(PoseSlidersWindow, ADigitsSliderTurnsItsDofAndItsResetPutsOnlyThatDigitAtRest) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs these tests under xvfb-run)";
  constexpr int kTall = 1024;  // the digit's sliders below the library without a scroll
  const std::string rig_path = copy_hand(PoseAngles{{"index_mcp", {{"flex", 30}}}, {"middle_mcp", {{"flex", 20}}}});
  const Rig rig = load_rig(rig_path).rig;
  const Joint& pip = rig.skeleton.joint(*rig.skeleton.find("index_pip"));
  const Dof& flex = pip.dofs[*rig.skeleton.find_dof(*rig.skeleton.find("index_pip"), "flex")];

  EditorProcess editor(rig_path, kWidth, kTall, path("editor.log"));
  ShadowPanels shadow(rig_path, kWidth, kTall);
  const auto click_at = [&](ImVec2 at) {
    editor.click(static_cast<int>(at.x), static_cast<int>(at.y));
    shadow.click(at);
  };
  const auto click = [&](const char* id) { click_item(editor, shadow, "Properties", id); };
  click("Pose");
  click("index");  // the digit's tree: a label and a slider per DOF, and its reset
  // A click on the slider sets it where it was clicked: the middle of its limits.
  const auto slider = item_rect(shadow, "Properties", id_in("Properties", {"index", "##index_pip.flex"}));
  ASSERT_TRUE(slider) << "no index_pip.flex slider";
  click_at({slider->centre_x(), slider->centre_y()});
  ASSERT_TRUE(wait_until([&] { return editor.title().ends_with(" *"); })) << "the slider changed nothing";
  save(editor, rig_path);
  Rig posed = load_rig(rig_path).rig;
  ASSERT_TRUE(posed.pose && posed.pose->count("index_pip"));
  EXPECT_NEAR(posed.pose->at("index_pip").at("flex"), (flex.min + flex.max) / 2, 0.1 * (flex.max - flex.min));
  const double turned = posed.pose->at("index_pip").at("flex");

  const auto reset = item_rect(shadow, "Properties", id_in("Properties", {"index", "reset index"}));
  ASSERT_TRUE(reset) << "no reset index button";
  click_at({reset->centre_x(), reset->centre_y()});
  keep_shot(editor.screenshot(), "pose-digit-reset");
  save(editor, rig_path);
  posed = load_rig(rig_path).rig;
  ASSERT_TRUE(posed.pose);
  for (const auto& [joint, dofs] : *posed.pose)
    for (const auto& [dof, degrees] : dofs)
      if (joint.starts_with("index")) {
        EXPECT_EQ(degrees, 0) << joint << "." << dof << " not reset";
      }
  ASSERT_TRUE(posed.pose->count("middle_mcp")) << "another digit was reset";
  EXPECT_EQ(posed.pose->at("middle_mcp").at("flex"), 20) << "another digit was reset";
  // One undo step gives the digit its angles back.
  editor.key("ctrl+z");
  save(editor, rig_path);
  posed = load_rig(rig_path).rig;
  ASSERT_TRUE(posed.pose && posed.pose->count("index_mcp") && posed.pose->count("index_pip")) << "Ctrl+Z did not give index its angles back";
  EXPECT_EQ(posed.pose->at("index_mcp").at("flex"), 30);
  EXPECT_EQ(posed.pose->at("index_pip").at("flex"), turned);
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(), 0);
}

}  // namespace
}  // namespace handrig::ui_test
