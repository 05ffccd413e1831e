// Fixes 1 and 6 of issue 19 in the real window, on the bundled hand seen from the back (number
// key 2): a box over the gap between the index and middle fingers takes only the points the camera
// sees unless x-ray is on; the Wrinkle tool's box keeps to its wrinkle's digit and says what it
// left out (Ctrl+drag takes them too), and in the influenced step leaves the wrinkle's own line
// alone; the Select tool's box names the digits it spans. A point placed next to a DIP while the
// DIP's wrinkle is selected joins that wrinkle, not the PIP's whose segment holds the skin there.
// What went where is read from the saved rig; the status line from the window's pixels.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>

#include "editor/joint_segments.h"
#include "editor/point_digits.h"
#include "editor/rig_lookup.h"
#include "editor/spawn_placement.h"
#include "render/image.h"
#include "rig/rig_file.h"
#include "screen_text.h"
#include "support/rig_fixtures.h"
#include "support/temp_dir.h"
#include "ui/panel_layout.h"
#include "window_geometry.h"
#include "window_status.h"
#include "window_test.h"
#include "x_window_capture.h"

namespace handrig::ui_test {
namespace {
namespace fs = std::filesystem;

using ::testing::HasSubstr;

// As wide as the Xvfb screen, so that the status line's longer messages on the bundled hand show whole.
constexpr int kWidth = 1280, kHeight = 900;

bool has(const std::vector<int>& ids, int id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

class SelectionWindow : public testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs these tests under xvfb-run)";
    const fs::path assets = fs::path(HANDRIG_SOURCE_DIR) / "assets";
    for (const char* file : {"hand.rig.json", "hand.obj"}) fs::copy_file(assets / file, dir_ / file);
    rig_ = path("hand.rig.json");
  }

  void save(EditorProcess& editor) {
    const auto before = fs::last_write_time(rig_);
    editor.key("ctrl+s");
    ASSERT_TRUE(wait_until([&] { return fs::last_write_time(rig_) != before; }, std::chrono::seconds(60))) << "Ctrl+S wrote nothing";
  }
  /// The window's status line once it holds `part` (at most 20 s), kept as `keep_as`.png.
  std::string status_once_it_holds(const std::string& part, const std::string& keep_as) const {
    return ui_test::status_once_it_holds(text_, kWidth, kHeight, part, dir_.string(), keep_as);
  }
  /// The pixel of a point of `ids` that a click there picks (the nearest visible point to it).
  std::optional<WindowGeometry::Point> clickable(const WindowGeometry& g, const std::vector<int>& ids) const {
    const editor::EditorState& state = g.workspace().state();
    for (const int id : ids) {
      const auto at = g.of(state.control_pose().positions[*state.rig().point_index(id)]);
      if (g.workspace().editor().point_at({double(at.x), double(at.y)}) == id) return at;
    }
    return std::nullopt;
  }
  /// Ctrl+click with the Wrinkle tool on a point of wrinkle `name`'s line: that wrinkle is the one edited.
  void select_wrinkle(EditorProcess& editor, const WindowGeometry& g, const std::string& name) {
    const Rig& rig = g.workspace().state().rig();
    std::vector<int> own;
    for (const int id : rig.wrinkles[*rig.wrinkle_index(name)].wrinkle_points)
      if (editor::wrinkle_of_point(rig, id)->name == name) own.push_back(id);
    const auto at = clickable(g, own);
    ASSERT_TRUE(at) << "no point of " << name << "'s line to click on";
    editor.key("k");
    editor.click(at->x, at->y, "ctrl");
  }

  std::string rig_;
  ScreenText text_;
};

TEST_F(SelectionWindow, ABoxOverTheIndexMiddleGapTakesOnlyVisiblePointsOfTheWrinklesDigitAndSaysWhatItLeftOut) {
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const editor::Editor& model = geometry.workspace().editor();
  const Rig& before = geometry.workspace().state().rig();
  // From the index's PIP to the middle's, over the proximal phalanges on both sides of the gap.
  const auto a = geometry.joint("index_pip"), b = geometry.joint("middle_pip"), m = geometry.joint("index_mcp");
  const int half = std::abs(m.y - a.y) / 2;
  const view::Pixel from{double(std::min(a.x, b.x)), double(std::min(a.y, b.y))};
  const view::Pixel to{double(std::max(a.x, b.x)), double(std::max(a.y, b.y) + half)};
  // Every point in the box, and those the skin does not hide (Editor::point_visible: the ray from
  // the eye meets no skin before the point).
  const std::vector<int> xray = model.points_in_box(from, to, true);
  std::vector<int> visible;
  std::copy_if(xray.begin(), xray.end(), std::back_inserter(visible), [&](int id) { return model.point_visible(id); });
  const int index = *editor::joint_digit(before.skeleton, *before.skeleton.find("index_pip"));
  const Wrinkle& pip_before = before.wrinkles[*before.wrinkle_index("index_pip")];
  const std::vector<int>& wrinkle_before = pip_before.influenced_points;
  const std::vector<int> boxed = editor::without(editor::without(visible, wrinkle_before), pip_before.wrinkle_points);
  const std::vector<int> own = editor::points_of_digit(before, boxed, index);
  // The box is a fair test: it holds points the skin hides and points of the middle finger.
  ASSERT_GT(xray.size(), visible.size()) << "the box holds no hidden points";
  ASSERT_GT(boxed.size(), own.size()) << "the box holds no other digit's visible points";
  ASSERT_FALSE(own.empty());
  ASSERT_NE(editor::without(pip_before.wrinkle_points, visible), pip_before.wrinkle_points) << "the box holds none of the line";

  EditorProcess editor(rig_, kWidth, kHeight, path("editor.log"));
  editor.key("2");
  select_wrinkle(editor, geometry, "index_pip");
  editor.key("i");
  editor.drag(int(from.x), int(from.y), int(to.x), int(to.y));
  ASSERT_TRUE(wait_until([&] { return editor.title().ends_with(" *"); }, std::chrono::seconds(60))) << "the box added nothing";
  const std::string status = status_once_it_holds("left out", "wrinkle-box-over-the-gap");
  EXPECT_THAT(status, HasSubstr("added " + std::to_string(own.size()) + " points; left out " + std::to_string(boxed.size() - own.size()) +
                                " on other digits"))
      << status;
  save(editor);
  const Rig after = load_rig(rig_).rig;
  std::vector<int> added = editor::without(after.wrinkles[*after.wrinkle_index("index_pip")].influenced_points, wrinkle_before);
  for (const int id : added) {
    EXPECT_TRUE(has(visible, id)) << "point " << id << " is hidden from the camera";
    EXPECT_EQ(editor::point_digit(before, id), index) << "point " << id << " is on another digit";
  }
  std::vector<int> expected = own;
  std::sort(added.begin(), added.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(added, expected);
  EXPECT_EQ(after.wrinkles[*after.wrinkle_index("index_pip")].wrinkle_points, pip_before.wrinkle_points)
      << "the box over the line took points off the line";

  // Ctrl+drag takes the other digits' visible points too, and says how many.
  const std::vector<int> others = editor::without(boxed, own);
  editor.drag(int(from.x), int(from.y), int(to.x), int(to.y), "ctrl");
  const std::string with_ctrl = status_once_it_holds("of them on other digits", "wrinkle-box-with-ctrl");
  EXPECT_THAT(with_ctrl, HasSubstr("added " + std::to_string(others.size()) + " points, " + std::to_string(others.size()) +
                                   " of them on other digits than index_pip"))
      << with_ctrl;
  save(editor);
  const Rig taken = load_rig(rig_).rig;
  std::vector<int> all_added = editor::without(taken.wrinkles[*taken.wrinkle_index("index_pip")].influenced_points, wrinkle_before);
  std::vector<int> all_expected = editor::without(visible, pip_before.wrinkle_points);
  all_expected = editor::without(all_expected, wrinkle_before);
  std::sort(all_added.begin(), all_added.end());
  std::sort(all_expected.begin(), all_expected.end());
  EXPECT_EQ(all_added, all_expected) << "Ctrl+drag: every visible point of the box that the wrinkle did not hold";

  // The Select tool's box: the visible points, and the status names both digits; with x-ray (X)
  // every point in the box.
  editor.key("q");
  editor.drag(int(from.x), int(from.y), int(to.x), int(to.y));
  const std::vector<std::string> digits = editor::digits_of_points(before, visible);
  ASSERT_EQ(digits.size(), 2u);
  const std::string selected = status_once_it_holds("points selected", "select-box-over-the-gap");
  EXPECT_THAT(selected, HasSubstr(std::to_string(visible.size()) + " points selected, on 2 digits: " + digits[0] + " " + digits[1]))
      << selected;
  editor.key("x");
  editor.drag(int(from.x), int(from.y), int(to.x), int(to.y));
  const std::string xrayed = status_once_it_holds(std::to_string(xray.size()) + " points selected", "select-box-with-xray");
  EXPECT_THAT(xrayed, HasSubstr(std::to_string(xray.size()) + " points selected")) << xrayed;
  editor.key("ctrl+q");
  editor.key("d");
  EXPECT_EQ(editor.wait_exit(std::chrono::seconds(60)), 0);
}

TEST_F(SelectionWindow, APointPlacedNextToTheDipJoinsTheSelectedDipWrinkleNotThePips) {
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const editor::EditorState& state = geometry.workspace().state();
  const Rig& before = state.rig();
  const int pip = *before.skeleton.find("index_pip");
  const glm::dvec3 dip_centre = before.skeleton.joint(*before.skeleton.find("index_dip")).center;
  // The pixel nearest the DIP whose skin is on the PIP's segment (the middle phalanx).
  const auto dip = geometry.joint("index_dip");
  std::optional<WindowGeometry::Point> at;
  double nearest = 1e300;
  for (int y = dip.y - 40; y <= dip.y + 40; ++y)
    for (int x = dip.x - 40; x <= dip.x + 40; ++x) {
      const auto pick = geometry.workspace().editor().pick_skin({double(x), double(y)});
      if (!pick) continue;
      const glm::dvec3 rest = editor::rest_point(state.mesh(), *pick);
      if (editor::segment_joint(before.skeleton, rest) != pip) continue;
      if (const double d = glm::distance(rest, dip_centre); d < nearest) nearest = d, at = WindowGeometry::Point{x, y};
    }
  ASSERT_TRUE(at) << "no skin of the middle phalanx near the DIP";

  EditorProcess editor(rig_, kWidth, kHeight, path("editor.log"));
  editor.key("2");
  select_wrinkle(editor, geometry, "index_dip");
  editor.key("p");
  editor.click(at->x, at->y);
  ASSERT_TRUE(wait_until([&] { return editor.title().ends_with(" *"); }, std::chrono::seconds(60))) << "the click placed nothing";
  const std::string status = status_once_it_holds("influenced by", "placed-next-to-the-dip");
  EXPECT_THAT(status, HasSubstr("influenced by the selected wrinkle index_dip")) << status;
  save(editor);
  const Rig after = load_rig(rig_).rig;
  ASSERT_EQ(after.points.size(), before.points.size() + 1);
  const int id = after.points.back().id;
  EXPECT_TRUE(has(after.wrinkles[*after.wrinkle_index("index_dip")].influenced_points, id)) << "not in the selected wrinkle";
  EXPECT_FALSE(has(after.wrinkles[*after.wrinkle_index("index_pip")].influenced_points, id)) << "it slipped into index_pip";
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(std::chrono::seconds(60)), 0);
}

/// A Select click where only a point behind the skin projects selects nothing; with x-ray (X) it
/// selects that point. On the finger rig, whose points are few enough to leave such places.
TEST_F(SelectionWindow, AClickSelectsOnlyAPointTheCameraSeesUnlessXRay) {
  for (const char* file : {"finger.rig.json", "finger.obj"}) fs::copy_file(testing::kRigData + file, dir_ / file);
  rig_ = path("finger.rig.json");
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const editor::Editor& model = geometry.workspace().editor();
  const editor::EditorState& state = model.state();
  // A hidden point with no point the camera sees within the pick radius of its pixel.
  const double radius = model.options().point_pick_radius_px;
  const auto seen_near = [&](WindowGeometry::Point s) {
    for (std::size_t k = 0; k < state.rig().points.size(); ++k) {
      const auto q = geometry.of(state.control_pose().positions[k]);
      if (std::hypot(q.x - s.x, q.y - s.y) <= radius + 1 && model.point_visible(state.rig().points[k].id)) return true;
    }
    return false;
  };
  std::optional<WindowGeometry::Point> at;
  int hidden = -1;
  for (std::size_t k = 0; k < state.rig().points.size() && !at; ++k) {
    const int id = state.rig().points[k].id;
    const auto s = geometry.of(state.control_pose().positions[k]);
    if (!model.point_visible(id) && !seen_near(s) && model.point_at({double(s.x), double(s.y)}, true) == id) at = s, hidden = id;
  }
  ASSERT_TRUE(at) << "no hidden point alone under its pixel";
  const PixelRegion properties = [&] {
    const ui::PanelRect r = ui::layout_panels(kWidth, kHeight, 0, 1).properties;
    return PixelRegion{int(r.x), int(r.y), int(r.x + r.width), int(r.y + r.height)};
  }();
  const std::string none = "none selected (Select tool: click,";

  EditorProcess editor(rig_, kWidth, kHeight, path("editor.log"));
  editor.key("2");
  editor.key("q");
  editor.click(at->x, at->y);
  editor.key("2");  // after the click (events run in order): once its note shows, the click was handled
  status_once_it_holds("back view", "click-on-a-hidden-point");
  EXPECT_TRUE(text_.find(shown_window(), none, properties)) << "the click selected a point hidden behind the skin";
  editor.key("x");
  editor.click(at->x, at->y);
  const std::string status = status_once_it_holds("control point", "click-on-a-hidden-point-xray");
  EXPECT_THAT(status, HasSubstr("control point " + std::to_string(hidden))) << status;
  EXPECT_FALSE(text_.find(shown_window(), none, properties)) << "x-ray: the click selected nothing";
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(), 0);
}

/// Keys and clicks in one frame act in the order they came: a click with the Select tool followed
/// at once by P (Place tool) selects, and places nothing. On the bundled hand a frame after a view
/// change takes long enough for the click and the key to arrive together.
TEST_F(SelectionWindow, AClickMeetsTheToolOfTheKeysBeforeItNotOfTheKeysAfter) {
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const auto palm = geometry.joint("middle_mcp");  // on the back of the hand, on skin
  ASSERT_TRUE(geometry.workspace().editor().pick_skin({double(palm.x), double(palm.y + 30)}));
  EditorProcess editor(rig_, kWidth, kHeight, path("editor.log"));
  editor.key("5");
  editor.key("q");
  status_once_it_holds("Select tool", "select-tool-before-the-burst");
  const std::string window = window_named("^handrig");
  xdotool("key 2 mousemove --window " + window + " " + std::to_string(palm.x) + " " + std::to_string(palm.y + 30) + " click 1 key p");
  const std::string status = status_once_it_holds("Place tool", "click-then-place-key");
  EXPECT_THAT(status, HasSubstr("Place tool")) << status;
  EXPECT_FALSE(editor.title().ends_with(" *")) << "the click placed a point: it met the tool chosen after it";
  editor.key("ctrl+q");
  editor.key("d");
  EXPECT_EQ(editor.wait_exit(std::chrono::seconds(60)), 0);
}

}  // namespace
}  // namespace handrig::ui_test
