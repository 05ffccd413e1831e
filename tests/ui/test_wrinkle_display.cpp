// Fix 10 of issue 19 in the real window: only the selected wrinkle's points (O), its influence
// (Shift+O: its points, its influenced set ringed, the skin it moves as a heat map), a dark ring
// round selected points that shows on amber ones, and the legend of the colours.
#include <gtest/gtest.h>

#include <cmath>

#include "render/image.h"
#include "render/palette.h"
#include "rig/rig_file.h"
#include "ui/panel_layout.h"
#include "ui/rig_scene.h"
#include "window_geometry.h"
#include "window_test.h"

namespace handrig::ui_test {
namespace {

using Rgb = std::array<int, 3>;

Rgb rgb_of(render::Rgb c) { return {int(c.r * 255 + 0.5f), int(c.g * 255 + 0.5f), int(c.b * 255 + 0.5f)}; }

/// The pixels within `radius` of (x, y) whose colour is within `tolerance` (sum of channel
/// differences) of `rgb`.
int near_colour(const render::Image& image, int x, int y, int radius, Rgb rgb, int tolerance = 90) {
  int n = 0;
  for (int j = y - radius; j <= y + radius; ++j)
    for (int i = x - radius; i <= x + radius; ++i) {
      if (i < 0 || j < 0 || i >= image.width || j >= image.height || (i - x) * (i - x) + (j - y) * (j - y) > radius * radius) continue;
      const auto p = image.at(i, j);
      if (std::abs(p[0] - rgb[0]) + std::abs(p[1] - rgb[1]) + std::abs(p[2] - rgb[2]) < tolerance) ++n;
    }
  return n;
}

/// Pixels in the annulus [r0, r1] around (x, y) darker than `sum` (R + G + B).
int dark_in_annulus(const render::Image& image, int x, int y, double r0, double r1, int sum = 90) {
  int n = 0;
  for (int j = y - int(r1) - 1; j <= y + int(r1) + 1; ++j)
    for (int i = x - int(r1) - 1; i <= x + int(r1) + 1; ++i) {
      const double d = std::hypot(i - x, j - y);
      if (d < r0 || d > r1 || i < 0 || j < 0 || i >= image.width || j >= image.height) continue;
      const auto p = image.at(i, j);
      if (p[0] + p[1] + p[2] < sum) ++n;
    }
  return n;
}

class WrinkleDisplayWindow : public FingerWindowTest {
 protected:
  /// The first point of `ids` the camera sees.
  int visible_point(const WindowGeometry& g, const std::vector<int>& ids) const {
    for (const int id : ids)
      if (g.workspace().editor().point_visible(id)) return id;
    ADD_FAILURE() << "no visible point";
    return ids.front();
  }
  WindowGeometry::Point at(const WindowGeometry& g, int id) const {
    return g.of(g.workspace().state().control_pose().positions[*g.workspace().state().rig().point_index(id)]);
  }
};

TEST_F(WrinkleDisplayWindow, OnlyTheSelectedWrinklesPointsThenItsInfluenceAsAHeatMap) {
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const Rig& rig = geometry.workspace().state().rig();
  const Wrinkle& pip = rig.wrinkles[*rig.wrinkle_index("pip")];
  const int line_point = visible_point(geometry, pip.wrinkle_points);
  const auto line_at = at(geometry, line_point), pip_joint = geometry.joint("pip");
  // Below the pip line the points are the mcp wrinkle's: blue and amber dots there go with O
  // (counted over the finger's width, clear of the legend).
  const Rgb blue = rgb_of(render::palette::standard_point), amber = rgb_of(render::palette::constraint_point);
  const int left = geometry.of({-1.6, 2, 0}).x, right = geometry.of({1.6, 2, 0}).x;
  const auto count_in = [&](const render::Image& image, int y0, int y1, Rgb rgb) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = left; x < right; ++x) n += near_colour(image, x, y, 0, rgb, 60);
    return n;
  };
  const int below0 = pip_joint.y + 40, below1 = geometry.of({0, 0.3, 0}).y;

  auto editor = start();
  editor->key("2");
  editor->key("k");
  editor->click(line_at.x, line_at.y, "ctrl");  // the Wrinkle tool: Ctrl+click selects the point's wrinkle
  const render::Image all = render::read_png(editor->screenshot());
  EXPECT_GT(count_in(all, below0, below1, blue), 200) << "the mcp wrinkle's points are drawn at first";

  editor->key("o");
  const std::string only_shot = editor->screenshot();
  keep_shot(only_shot, "only-its-wrinkle");
  const render::Image only = render::read_png(only_shot);
  EXPECT_LT(count_in(only, below0, below1, blue), 20) << "O left the other wrinkle's points drawn";
  EXPECT_GT(count_in(only, line_at.y - 10, line_at.y + 10, amber), 40) << "O hid the wrinkle's own line points";

  editor->key("o");
  editor->key("shift+o");
  const std::string heat_shot = editor->screenshot();
  keep_shot(heat_shot, "wrinkle-influence");
  const render::Image heat = render::read_png(heat_shot);
  // The fingertip moves most (yellow-orange: red high, blue low); the base does not move (indigo:
  // blue above red).
  const auto tip = geometry.of({0, 7.5, 0.9}), base = geometry.of({0, 0.6, 0.9});
  const auto t = heat.at(tip.x, tip.y), b = heat.at(base.x, base.y), b0 = only.at(base.x, base.y);
  EXPECT_GT(t[0], 150);
  EXPECT_GT(t[0], t[2] + 60) << "tip " << int(t[0]) << " " << int(t[1]) << " " << int(t[2]);
  // The skin's own colour has red high and blue low too: the tip's colour changed from it.
  const auto t0 = only.at(tip.x, tip.y);
  EXPECT_GT(std::abs(t[0] - t0[0]) + std::abs(t[1] - t0[1]) + std::abs(t[2] - t0[2]), 60)
      << "the tip kept the skin's colour " << int(t0[0]) << " " << int(t0[1]) << " " << int(t0[2]);
  EXPECT_GT(b[2], b[0]) << "base " << int(b[0]) << " " << int(b[1]) << " " << int(b[2]);
  EXPECT_LT(b0[2], b0[0]) << "the base was skin-coloured before";
  // A light ring around a visible influenced point.
  const int influenced = visible_point(geometry, pip.influenced_points);
  const auto inf_at = at(geometry, influenced);
  int light = 0;
  for (int j = inf_at.y - 16; j <= inf_at.y + 16; ++j)
    for (int i = inf_at.x - 16; i <= inf_at.x + 16; ++i) {
      const auto p = heat.at(i, j);
      if (p[0] > 215 && p[1] > 225 && p[2] > 235) ++light;
    }
  EXPECT_GT(light, 8) << "no light ring round influenced point " << influenced;
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(WrinkleDisplayWindow, ASelectedAmberPointGetsADarkRingAndTheLegendShowsThePointColours) {
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const Rig& rig = geometry.workspace().state().rig();
  std::vector<int> constraints;  // amber, and not an axis point (which a white marker covers)
  for (const RigPoint& p : rig.points) {
    bool axis = false;
    for (const Wrinkle& w : rig.wrinkles) axis |= w.axis_points && (w.axis_points->first == p.id || w.axis_points->second == p.id);
    if (p.kind == PointKind::Constraint && !axis) constraints.push_back(p.id);
  }
  const int id = visible_point(geometry, constraints);
  const auto c = at(geometry, id);
  const auto& state = geometry.workspace().state();
  const double radius = ui::OverlaySizes::for_diagonal(view::bounds_of(state.mesh().positions).diagonal()).point_radius;
  const glm::dvec3 centre = state.control_pose().positions[*rig.point_index(id)];
  const auto edge = geometry.of(centre + state.view.camera.up() * radius);
  const double r = std::hypot(edge.x - c.x, edge.y - c.y);

  auto editor = start();
  editor->key("2");
  const render::Image before = render::read_png(editor->screenshot());
  editor->key("q");
  editor->click(c.x, c.y);
  const std::string shot = editor->screenshot();
  keep_shot(shot, "selected-amber-point");
  const render::Image selected = render::read_png(shot);
  EXPECT_LT(dark_in_annulus(before, c.x, c.y, r + 0.5, r + 4), 4) << "dark round the point before it was selected";
  EXPECT_GT(dark_in_annulus(selected, c.x, c.y, r + 0.5, r + 4), 12) << "no dark ring round the selected point";

  // The legend, lower left of the 3D view: a swatch of each point kind.
  const ui::PanelLayout layout = ui::layout_panels(kWidth, kHeight, 0, 1);
  const int x0 = int(layout.outliner.width) + 8, y1 = int(layout.status.y);
  int blue = 0, amber = 0, green = 0;
  for (int y = y1 - 220; y < y1; ++y)
    for (int x = x0; x < x0 + 40; ++x) {
      blue += near_colour(selected, x, y, 0, rgb_of(render::palette::standard_point), 40);
      amber += near_colour(selected, x, y, 0, rgb_of(render::palette::constraint_point), 40);
      green += near_colour(selected, x, y, 0, rgb_of(render::palette::inflation_point), 40);
    }
  EXPECT_GT(blue, 15);
  EXPECT_GT(amber, 15);
  EXPECT_GT(green, 15);
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

}  // namespace
}  // namespace handrig::ui_test
