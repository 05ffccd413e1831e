// The rest of fixes 5 and 11 of issue 19 in the real window: a side panel's edge drags the
// column wider, and the next run opens with it as wide; Shift+5 switches to an orthographic view
// and back.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "render/image.h"
#include "ui/panel_layout.h"
#include "window_test.h"

namespace handrig::ui_test {
namespace {

class PanelWindow : public FingerWindowTest {};

int difference(const std::array<std::uint8_t, 4>& a, const std::array<std::uint8_t, 4>& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

TEST_F(PanelWindow, DraggingTheOutlinersEdgeWidensTheLeftColumn) {
  const ui::PanelLayout layout = ui::layout_panels(kWidth, kHeight, 0, 1);
  const int edge = static_cast<int>(layout.outliner.width), y = kHeight * 5 / 8;  // below the Outliner's rows
  auto editor = start();
  const render::Image before = render::read_png(editor->screenshot());
  editor->drag(edge - 1, y, edge + 79, y);
  const std::string shot = editor->screenshot();
  keep_shot(shot, "outliner-widened");
  const render::Image after = render::read_png(shot);
  const auto panel = after.at(edge / 2, y);
  EXPECT_GT(difference(before.at(edge + 40, y), panel), 20) << "the 3D view was there before";
  EXPECT_LT(difference(after.at(edge + 40, y), panel), 8) << "the panel did not widen";
  EXPECT_LT(difference(after.at(edge + 40, 150), after.at(edge / 2, 150)), 8) << "the Tools panel above did not follow";
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(PanelWindow, AWidenedColumnIsKeptForTheNextRun) {
  const KeptConfig config(path("config"));
  const ui::PanelLayout layout = ui::layout_panels(kWidth, kHeight, 0, 1);
  const int edge = static_cast<int>(layout.outliner.width), y = kHeight * 5 / 8;
  {
    auto editor = start();
    editor->drag(edge - 1, y, edge + 79, y);
    editor->screenshot();  // a frame after the drag, so that the sizes are in the workspace
    editor->key("ctrl+q");
    ASSERT_EQ(editor->wait_exit(), 0);
  }
  forget_shots();
  auto editor = start();
  const std::string shot = editor->screenshot();
  keep_shot(shot, "outliner-widened-after-restart");
  const render::Image reopened = render::read_png(shot);
  EXPECT_LT(difference(reopened.at(edge + 40, y), reopened.at(edge / 2, y)), 8) << "the widened column was not kept";
  EXPECT_GT(difference(reopened.at(edge + 120, y), reopened.at(edge / 2, y)), 20) << "the column took more than it was widened by";
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(PanelWindow, ShiftFiveTogglesAnOrthographicView) {
  auto editor = start();
  editor->key("5");
  const render::Image perspective = render::read_png(editor->screenshot());
  editor->key("shift+5");
  const std::string shot = editor->screenshot();
  keep_shot(shot, "orthographic");
  const render::Image ortho = render::read_png(shot);
  editor->key("shift+5");
  const render::Image back = render::read_png(editor->screenshot());
  const ui::PanelLayout layout = ui::layout_panels(kWidth, kHeight, 0, 1);
  const int x0 = static_cast<int>(layout.outliner.width) + 10, x1 = static_cast<int>(layout.properties.x) - 10;
  long changed = 0, restored = 0;
  for (int y = 40; y < kHeight - 200; ++y)
    for (int x = x0; x < x1; ++x) {
      changed += difference(perspective.at(x, y), ortho.at(x, y)) > 30;
      restored += difference(perspective.at(x, y), back.at(x, y)) > 30;
    }
  EXPECT_GT(changed, 2000) << "the orthographic picture looks like the perspective one";
  EXPECT_LT(restored, 50) << "Shift+5 again did not bring the perspective back";
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

}  // namespace
}  // namespace handrig::ui_test
