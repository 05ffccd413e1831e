// Fix 5 of issue 19 for the Outliner, in the real window at its default layout, read from its
// pixels (screen_text.h): each wrinkle's row shows its name, the joint (and DOF) it turns with and
// its line and influenced counts, and no row of the panel (skeleton, wrinkles, points) reaches the
// panel's right edge, where ImGui cuts what does not fit. The finger rig at 1024x768, the bundled
// hand at 1280x800 and 1024x768.
#include <gtest/gtest.h>

#include <filesystem>

#include "editor/rig_lookup.h"
#include "render/image.h"
#include "rig/rig_file.h"
#include "screen_text.h"
#include "shadow_panels.h"
#include "window_status.h"
#include "window_test.h"

namespace handrig::ui_test {
namespace {

/// Opens `rig` in a `width` x `height` editor; checks every Outliner row as the file header says
/// (the Skeleton section folded for the wrinkle rows, so that they all show without a scroll).
void expect_outliner_rows_whole(const std::string& rig, int width, int height, const std::string& log, const std::string& shot) {
  EditorProcess editor(rig, width, height, log);
  ShadowPanels shadow(rig, width, height);
  const ui::PanelRect p = shadow.layout().outliner;
  const PixelRegion panel{static_cast<int>(p.x), static_cast<int>(p.y), static_cast<int>(p.x + p.width), static_cast<int>(p.y + p.height)};
  // The pointer in the 3D view: left over a row by an earlier test, it would show that row's tooltip.
  editor.move_to(width / 2, height * 9 / 10);
  render::Image shown;
  wait_until([&] { return (shown = shown_window()).width == width; });
  const std::vector<std::string> tree_cut = text_at_right_edge(shown, panel);
  EXPECT_TRUE(tree_cut.empty()) << tree_cut.size() << " pixel rows of the Outliner reach its edge, first " << tree_cut.front();

  const auto skeleton = shadow.find("Outliner", "Skeleton");
  ASSERT_TRUE(skeleton) << "no Skeleton header in the Outliner";
  editor.click(static_cast<int>(skeleton->x), static_cast<int>(skeleton->y));
  shadow.click(*skeleton);
  editor.move_to(width / 2, height * 9 / 10);
  const auto header = shadow.find("Outliner", "Wrinkles"), points = shadow.find("Outliner", "Control points");
  ASSERT_TRUE(header && points) << "no Wrinkles or Control points header";
  const Rig& r = shadow.workspace().state().rig();
  ASSERT_FALSE(r.wrinkles.empty());
  const PixelRegion section{static_cast<int>(p.x), static_cast<int>(header->y) + 8, static_cast<int>(p.x + p.width),
                            static_cast<int>(points->y) - 6};
  const ScreenText text;
  // The fold shows on the editor's next frame: the last wrinkle's name in the section.
  wait_until([&] { return text.find(shown = shown_window(), r.wrinkles.back().name, section).has_value(); });
  keep_picture(shown, shot);
  for (const Wrinkle& w : r.wrinkles) {
    const auto name = text.find(shown, w.name, section);
    if (!name) {
      ADD_FAILURE() << "no row of " << w.name;
      continue;
    }
    // What the row says after its name, each right of the one before.
    PixelRegion row{name->first + 7 * static_cast<int>(w.name.size()), name->second - 2, section.x1, name->second + 15};
    for (const std::string& part :
         {editor::wrinkle_label(w), std::to_string(w.wrinkle_points.size()), std::to_string(w.influenced_points.size())}) {
      const auto at = text.find(shown, part, row);
      EXPECT_TRUE(at) << w.name << "'s row does not show " << part << " in full";
      if (at) row.x0 = at->first + 7 * static_cast<int>(part.size());
    }
  }
  const std::vector<std::string> cut = text_at_right_edge(shown, panel);
  EXPECT_TRUE(cut.empty()) << cut.size() << " pixel rows of the Outliner reach its edge, first " << cut.front();
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(), 0);
}

class OutlinerWindow : public FingerWindowTest {};

TEST_F(OutlinerWindow, EveryRowOfTheFingerRigIsWholeAtTheDefaultWidth) {
  expect_outliner_rows_whole(rig_, kWidth, kHeight, path("editor.log"), "outliner-finger-1024");
}

class OutlinerHandWindow : public testing::TempDirTest, public ::testing::WithParamInterface<std::pair<int, int>> {};

TEST_P(OutlinerHandWindow, EveryRowOfTheBundledHandIsWholeAtTheDefaultWidth) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs these tests under xvfb-run)";
  const std::string source = std::string(HANDRIG_SOURCE_DIR) + "/assets/";
  for (const char* file : {"hand.obj", "hand.rig.json"}) std::filesystem::copy_file(source + file, dir_ / file);
  const auto [width, height] = GetParam();
  expect_outliner_rows_whole(path("hand.rig.json"), width, height, path("editor.log"),
                             "outliner-hand-" + std::to_string(width));
}

INSTANTIATE_TEST_SUITE_P(DefaultSizes, OutlinerHandWindow, ::testing::Values(std::pair{1280, 800}, std::pair{1024, 768}));

}  // namespace
}  // namespace handrig::ui_test
