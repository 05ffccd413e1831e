// Fixes 2, 3 and 4 of issue 19 in the real window: the window redraws when its state changes with
// no input (a dialog opened from the menu, long work finished), a click that cannot place a point
// says so in the status line and leaves the next clicks working, and the status line tells the
// truth after a failed open and after orbiting away from a named view. The status line and the
// dialogs' titles are read from the window's pixels (screen_text.h); what the window shows with
// no input is read from the X server (x_window_capture.h), not by F12, whose key press redraws.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "editor/spawn_placement.h"
#include "render/image.h"
#include "rig/rig_file.h"
#include "screen_text.h"
#include "ui/panel_layout.h"
#include "window_geometry.h"
#include "window_test.h"
#include "window_status.h"
#include "x_window_capture.h"

namespace handrig::ui_test {
namespace {
namespace fs = std::filesystem;

using ::testing::HasSubstr;
using ::testing::Not;

class StatusWindow : public FingerWindowTest {
 protected:
  /// The window's status line once it holds `part` (at most 20 s), kept as `keep_as`.png.
  std::string status_once_it_holds(const std::string& part, const std::string& keep_as) const {
    return ui_test::status_once_it_holds(text_, kWidth, kHeight, part, dir_.string(), keep_as);
  }
  /// Whether the window, read with no event sent to it, shows `text` anywhere.
  bool window_shows(const std::string& text) const {
    const render::Image now = shown_window();
    return text_.find(now, text, {0, 0, now.width, now.height}).has_value();
  }
  /// Keeps what the window shows now (no event sent) as `name`.png.
  void keep_window(const std::string& name) const {
    const std::string file = path(name + ".png");
    render::write_png(shown_window(), file);
    keep_shot(file, name);
  }

  ScreenText text_;
};

TEST_F(StatusWindow, TheReaderReadsTheStatusLineTheEditorDraws) {
  auto editor = start();
  editor->key("2");
  const std::string status = status_once_it_holds("back view", "status-back-view");
  const std::size_t points = load_rig(rig_).rig.points.size();
  EXPECT_THAT(status, HasSubstr(std::to_string(points) + " control points")) << status;
  EXPECT_THAT(status, HasSubstr("| back view")) << status;
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(StatusWindow, PlacingAConstraintPointOnATakenVertexSaysSoInRedAndTheNextClickPlaces) {
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const editor::EditorState& state = geometry.workspace().state();
  const ui::PanelLayout layout = ui::layout_panels(kWidth, kHeight, 0, 1);
  // A constraint point the back view shows in the 3D view, whose pixel picks the skin so that a
  // constraint point placed there goes onto its own vertex.
  std::optional<WindowGeometry::Point> at;
  int taken = -1;
  for (std::size_t k = 0; k < state.rig().points.size() && !at; ++k) {
    const RigPoint& p = state.rig().points[k];
    if (p.kind != PointKind::Constraint || !geometry.workspace().editor().point_visible(p.id)) continue;
    const auto s = geometry.of(state.control_pose().positions[k]);
    if (s.x < layout.outliner.width + 20 || s.x > layout.properties.x - 20 || s.y < 40 || s.y > layout.status.y - 20) continue;
    const auto pick = geometry.workspace().editor().pick_skin({double(s.x), double(s.y)});
    if (pick && editor::spawned_point(state.mesh(), *pick, PointKind::Constraint, 0, std::nullopt).vertex == p.vertex)
      at = s, taken = p.id;
  }
  ASSERT_TRUE(at) << "no constraint point to click on";
  const std::size_t before = state.rig().points.size();
  const auto free = geometry.finger_skin_between_joints();

  auto editor = start();
  editor->key("2");
  editor->key("p");
  editor->click(at->x, at->y, "shift");
  const std::string why = "already holds constraint point " + std::to_string(taken);
  const std::string status = status_once_it_holds(why, "constraint-point-refused");
  EXPECT_THAT(status, HasSubstr(why));
  const render::Image refused = shown_window();
  EXPECT_TRUE(text_.shown_in_red(refused, why, status_bar_region(kWidth, kHeight))) << "the refusal is not shown as an error";
  EXPECT_FALSE(text_.find(refused, "Error", {0, 0, kWidth, kHeight})) << "a modal opened";
  EXPECT_FALSE(editor->title().ends_with(" *")) << "the refused click changed the rig";
  // The next click places a point.
  editor->click(free.x, free.y);
  ASSERT_TRUE(wait_until([&] { return editor->title().ends_with(" *"); }, std::chrono::seconds(10)))
      << "the click after the refused one placed nothing: " << status_line(text_, shown_window(), kWidth, kHeight);
  save(*editor);
  EXPECT_EQ(load_rig(rig_).rig.points.size(), before + 1);
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(StatusWindow, AFailedOpenSaysFailedNotDone) {
  const std::string broken = write_text("broken.rig.json", "{ \"format\": ");
  auto editor = start();
  editor->key("ctrl+o");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the dialog opens, its name field focused
  editor->type(broken);
  editor->key("Return");
  const std::string status = status_once_it_holds("broken.rig.json", "failed-open");
  EXPECT_THAT(status, HasSubstr("open broken.rig.json failed")) << status;
  EXPECT_THAT(status, Not(HasSubstr("done"))) << status;
  EXPECT_EQ(editor->title(), "handrig \xE2\x80\x94 finger.rig.json") << "the finger rig stays open";
  editor->key("Escape");  // the error's modal
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(StatusWindow, OrbitingAwayFromANamedViewNoLongerNamesIt) {
  const ui::PanelLayout layout = ui::layout_panels(kWidth, kHeight, 0, 1);
  const int x = int(layout.outliner.width + layout.properties.x) / 2, y = int(layout.status.y) / 2;
  auto editor = start();
  editor->key("5");
  EXPECT_THAT(status_once_it_holds("three-quarter view", "three-quarter-view"), HasSubstr("three-quarter view"));
  editor->drag(x, y, x + 80, y + 10, "alt");  // Alt+left drag orbits
  const std::string status = status_once_it_holds("yaw", "orbited");
  EXPECT_THAT(status, Not(HasSubstr("three-quarter"))) << status;
  EXPECT_THAT(status, HasSubstr("view: yaw")) << status;
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(StatusWindow, TheExportDialogAppearsWithoutMovingTheMouse) {
  auto editor = start();
  // The menu and its item where the window shows their labels.
  const auto click_label = [&](const std::string& label) {
    std::optional<std::pair<int, int>> at;
    wait_until([&] { return (at = text_.find(shown_window(), label, {0, 0, kWidth, kHeight})).has_value(); }, std::chrono::seconds(5));
    ASSERT_TRUE(at) << "the window shows no " << label;
    editor->click(at->first + 7 * int(label.size()) / 2, at->second + 6);
  };
  click_label("File");
  ASSERT_FALSE(window_shows("Choose a file"));
  click_label("Export posed mesh (OBJ)...");  // the pointer stays there: no event after the click
  EXPECT_TRUE(wait_until([&] { return window_shows("Choose a file"); }, std::chrono::seconds(5)))
      << "the dialog did not appear without input";
  keep_window("export-dialog-without-input");
  editor->key("Escape");
  // Ctrl+Q only once the dialog has closed: in the frame that closes it its name field still has
  // the keyboard.
  EXPECT_TRUE(wait_until([&] { return !window_shows("Choose a file"); }));
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(StatusWindow, TheWorkingBoxClosesWhenAnImportEndsWithoutInput) {
  const std::string mesh = std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj";
  auto editor = start();
  editor->key("ctrl+i");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the dialog opens, its name field focused
  editor->type(mesh);
  editor->key("Return");
  EXPECT_TRUE(wait_until([&] { return window_shows("Working"); }, std::chrono::seconds(10))) << "no progress shown";
  ASSERT_TRUE(wait_until([&] { return editor->title() == "handrig \xE2\x80\x94 untitled *"; }, std::chrono::seconds(120)))
      << "no new rig: " << editor->title();
  EXPECT_TRUE(wait_until([&] { return !window_shows("Working"); }, std::chrono::seconds(5)))
      << "the Working box stays after the import ended";
  keep_window("import-ended-without-input");
  editor->key("ctrl+q");
  editor->key("d");  // don't save the imported rig
  EXPECT_EQ(editor->wait_exit(std::chrono::seconds(60)), 0);
}

}  // namespace
}  // namespace handrig::ui_test
