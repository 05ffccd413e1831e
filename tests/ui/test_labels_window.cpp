// Fix 5 of issue 19 in the real window, read from its pixels (screen_text.h): the Morphology
// section names each finger's length in full ("finger_length.index", ...), where beside its slider the
// Properties column cut all five finger lengths to "finger_length". The Pose section of the
// bundled hand at 1024x768 shows each library pose's name and the digits of its copy and mirror
// combos in full (three buttons a row cut "tripod-grip", and the second combo "middle"). A
// selected point's properties end inside the column ("spawned on triangle T, offset O" ran past it).
#include <gtest/gtest.h>

#include <cstdio>

#include "render/image.h"
#include "editor/pose_library.h"
#include "shadow_item_rect.h"
#include "rig/morphology.h"
#include "screen_text.h"
#include "shadow_panels.h"
#include "window_geometry.h"
#include "window_status.h"
#include "window_test.h"

namespace handrig::ui_test {
namespace {

class LabelsWindow : public FingerWindowTest {};

/// Opens the Properties section `header` in the editor and in its shadow.
void open_section(EditorProcess& editor, ShadowPanels& shadow, const char* header) {
  const auto at = shadow.find("Properties", header);
  ASSERT_TRUE(at) << "no " << header << " header in Properties";
  editor.click(static_cast<int>(at->x), static_cast<int>(at->y));
  shadow.click(*at);
}

/// The pixels of the Properties column.
PixelRegion properties_column(const ShadowPanels& shadow) {
  const ui::PanelRect& p = shadow.layout().properties;
  return {static_cast<int>(p.x), static_cast<int>(p.y), static_cast<int>(p.x + p.width), static_cast<int>(p.y + p.height)};
}

/// The window as shown once each of `names` reads whole in `column` (a section opens on the
/// editor's next frame), or when wait_until gives up; `all` says which. Kept as SHOT.png in
/// HANDRIG_UI_SHOTS.
render::Image shown_with(const ScreenText& text, const std::vector<std::string>& names, const PixelRegion& column, const std::string& shot,
                         bool& all) {
  render::Image shown;
  all = wait_until([&] {
    shown = shown_window();
    for (const std::string& name : names)
      if (!text.find(shown, name, column)) return false;
    return true;
  });
  keep_picture(shown, shot);
  return shown;
}

TEST_F(LabelsWindow, MorphologyNamesEveryFingersLengthInFull) {
  auto editor = start();
  ShadowPanels shadow(rig_, kWidth, kHeight);
  open_section(*editor, shadow, "Morphology");
  const PixelRegion column = properties_column(shadow);
  const ScreenText text;
  std::vector<std::string> names;  // the five the column cut (those below them may need a scroll)
  for (const std::string& name : morph_parameter_names())
    if (name.starts_with("finger_length.")) names.push_back(name);
  ASSERT_EQ(names.size(), 5u);
  bool all = false;
  const render::Image shown = shown_with(text, names, column, "morphology-names", all);
  for (const std::string& name : names) EXPECT_TRUE(text.find(shown, name, column)) << name << " is not shown in full";
  EXPECT_TRUE(all);
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}


TEST_F(LabelsWindow, ASelectedPointsPropertiesEndInsideTheColumn) {
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const auto& state = geometry.workspace().state();
  // The spawned point the camera sees whose triangle has the most digits (the longest line).
  std::optional<int> id;
  int triangle = -1;
  for (const RigPoint& p : state.rig().points)
    if (p.triangle && *p.triangle > triangle && geometry.workspace().editor().point_visible(p.id)) id = p.id, triangle = *p.triangle;
  ASSERT_TRUE(id) << "no visible spawned point";
  const auto at = geometry.of(state.control_pose().positions[*state.rig().point_index(*id)]);
  auto editor = start();
  editor->key("2");
  editor->key("q");
  editor->click(at.x, at.y);
  ShadowPanels shadow(rig_, kWidth, kHeight);
  const PixelRegion column = properties_column(shadow);
  const ScreenText text;
  render::Image shown;
  const std::string label = "point " + std::to_string(*id);
  ASSERT_TRUE(wait_until([&] { return text.find(shown = shown_window(), label, column).has_value(); })) << "point " << *id << " not selected";
  keep_picture(shown, "point-properties");
  const RigPoint& point = state.rig().points[*state.rig().point_index(*id)];
  char offset[32];
  std::snprintf(offset, sizeof offset, "offset %.3f", point.offset.value_or(0));
  EXPECT_TRUE(text.find(shown, "spawned on triangle " + std::to_string(triangle), column)) << "no spawned-on line";
  EXPECT_TRUE(text.find(shown, offset, column)) << "no whole " << offset;
  const std::vector<std::string> cut = text_at_right_edge(shown, column);
  EXPECT_TRUE(cut.empty()) << cut.size() << " pixel rows of Properties reach its edge, first " << cut.front();
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(LabelsWindow, ASelectedWrinklesInflationCurveSaysWhatToDoInFull) {
  auto editor = start();
  ShadowPanels shadow(rig_, kWidth, kHeight);
  const auto row = item_rect(shadow, "Outliner", outliner_wrinkle_row("pip"));
  ASSERT_TRUE(row) << "no row of pip in the Outliner";
  editor->click(static_cast<int>(row->centre_x()), static_cast<int>(row->centre_y()));
  const PixelRegion column = properties_column(shadow);
  const ScreenText text;
  render::Image shown;
  const bool whole = wait_until([&] { return text.find(shown = shown_window(), "(drag the knots)", column).has_value(); });
  keep_picture(shown, "wrinkle-properties");
  EXPECT_TRUE(whole) << "the inflation curve's line is not shown in full";
  EXPECT_TRUE(text.find(shown, "Inflation: the 1", column)) << "the Inflation button is not shown in full";
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

class PoseLabelsWindow : public testing::TempDirTest {};

TEST_F(PoseLabelsWindow, ThePoseSectionShowsEveryLibraryPoseAndBothDigitsInFull) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs these tests under xvfb-run)";
  constexpr int kWidth = 1024, kHeight = 768;
  const std::string source = std::string(HANDRIG_SOURCE_DIR) + "/assets/";
  for (const char* file : {"hand.obj", "hand.rig.json"}) std::filesystem::copy_file(source + file, dir_ / file);
  const std::string rig = path("hand.rig.json");
  EditorProcess editor(rig, kWidth, kHeight, path("editor.log"));
  ShadowPanels shadow(rig, kWidth, kHeight);
  open_section(editor, shadow, "Pose");
  const PixelRegion column = properties_column(shadow);
  std::vector<std::string> names;
  for (const editor::LibraryPose& pose : editor::library_poses(source + "poses")) names.push_back(pose.name);
  ASSERT_GE(names.size(), 8u);
  // The two combos' rows: each shows its digit whole (index, middle by default).
  const auto from = item_rect(shadow, "Properties", "to##copy_from"), to = item_rect(shadow, "Properties", "##copy_to");
  ASSERT_TRUE(from && to) << "no copy combos";
  const auto row_of = [](const ItemRect& r) {
    return PixelRegion{static_cast<int>(r.x0) - 2, static_cast<int>(r.y0) - 2, static_cast<int>(r.x1) + 2, static_cast<int>(r.y1) + 3};
  };
  const ScreenText text;
  bool all = false;
  const render::Image shown = shown_with(text, names, column, "pose-section-names", all);
  for (const std::string& name : names) EXPECT_TRUE(text.find(shown, name, column)) << "library pose " << name << " is not shown in full";
  EXPECT_TRUE(all);
  EXPECT_TRUE(text.find(shown, "index", row_of(*from))) << "the first combo does not show index in full";
  EXPECT_TRUE(text.find(shown, "middle", row_of(*to))) << "the second combo does not show middle in full";
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(), 0);
}

}  // namespace
}  // namespace handrig::ui_test
