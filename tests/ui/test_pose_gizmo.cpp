// The Pose tool's rotation gizmo in the real window: a drag around the selected joint's ring turns
// that DOF by the angle swept, shown by the cursor, clamped to its limits, one undo step a drag.
#include <gtest/gtest.h>

#include <cmath>

#include "editor/joint_gizmo.h"
#include "render/image.h"
#include "rig/rig_file.h"
#include "window_geometry.h"
#include "window_test.h"

namespace handrig::ui_test {
namespace {

class PoseGizmoWindow : public FingerWindowTest {};

/// The number of pixels in the rectangle whose colour is near `rgb`.
int pixels_near(const render::Image& image, int x0, int y0, int x1, int y1, std::array<int, 3> rgb) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
      const auto p = image.at(x, y);
      if (std::abs(p[0] - rgb[0]) + std::abs(p[1] - rgb[1]) + std::abs(p[2] - rgb[2]) < 60) ++n;
    }
  return n;
}

TEST_F(PoseGizmoWindow, DraggingTheSelectedJointsRingTurnsItsDofClampedAndUndoneInOneStep) {
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::side);
  const auto& state = geometry.workspace().state();
  const int pip = *state.rig().skeleton.find("pip");
  const editor::GizmoRing ring = editor::joint_rings(state, pip).at(0);
  const auto on_ring = [&](double degrees) { return geometry.of(ring.at(degrees)); };
  const auto centre = geometry.joint("pip");

  auto editor = start();
  editor->key("4");
  editor->key("r");
  editor->click(centre.x, centre.y);  // selects pip: its ring appears
  const render::Image before = render::read_png(editor->screenshot());
  const auto top = on_ring(0);
  // The ring's colour (red for the first DOF) around its rest mark, none there before.
  const int red_after_select = pixels_near(before, top.x - 12, top.y - 12, top.x + 12, top.y + 12, {235, 80, 70});
  EXPECT_GT(red_after_select, 10) << "no ring drawn at the joint's rest mark";

  // Around the ring from 0 to 40 degrees in small steps, a screenshot while the button is held.
  editor->press(top.x, top.y);
  for (int t = 5; t <= 40; t += 5) editor->move_to(on_ring(t).x, on_ring(t).y);
  const std::string during = editor->screenshot(true);
  keep_shot(during, "gizmo-dragging");
  editor->release();
  ASSERT_TRUE(wait_until([&] { return editor->title().ends_with(" *"); })) << "the ring drag changed nothing";
  save(*editor);
  Rig posed = load_rig(rig_).rig;
  ASSERT_TRUE(posed.pose.has_value());
  EXPECT_NEAR(posed.pose->at("pip").at("flex"), 40, 1.5);
  EXPECT_FALSE(posed.pose->count("mcp")) << "only the ring's joint turned";
  // The angle is written by the cursor while dragging: light text on a dark box right of it.
  const render::Image shot = render::read_png(during);
  const auto end = on_ring(40);
  EXPECT_GT(pixels_near(shot, end.x + 14, end.y + 8, end.x + 240, end.y + 34, {255, 235, 120}), 20) << "no angle by the cursor";

  // On past the limit (110): the angle stops there.
  editor->press(end.x, end.y);
  for (int t = 50; t <= 170; t += 10) editor->move_to(on_ring(t).x, on_ring(t).y);
  editor->release();
  save(*editor);
  posed = load_rig(rig_).rig;
  EXPECT_EQ(posed.pose->at("pip").at("flex"), 110);
  keep_shot(editor->screenshot(), "gizmo-at-limit");

  // One Ctrl+Z undoes the whole second drag.
  editor->key("ctrl+z");
  save(*editor);
  posed = load_rig(rig_).rig;
  EXPECT_NEAR(posed.pose->at("pip").at("flex"), 40, 1.5);
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

}  // namespace
}  // namespace handrig::ui_test
