// Fix 11 of issue 19 in the real window (the orthographic toggle is test_panel_window.cpp's): F
// and the keypad's . frame the selection, Home frames all again; the keypad's digits choose the
// views as the digits do; the wheel zooms towards the point under the cursor (the picture grows
// about that point, not about the view's centre); the view and the display toggles, and the
// recent rigs, are kept when the editor is started again (one user settings folder for both runs).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "render/image.h"
#include "shadow_item_rect.h"
#include "shadow_panels.h"
#include "ui/panel_layout.h"
#include "window_test.h"

namespace handrig::ui_test {
namespace {

int difference(const std::array<std::uint8_t, 4>& a, const std::array<std::uint8_t, 4>& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

class NavigationWindow : public FingerWindowTest {
 protected:
  /// The 3D view's part of the window: between the side columns, below the menu, above the status bar.
  struct Area {
    int x0, y0, x1, y1;
  };
  Area view_area() const {
    const ui::PanelLayout layout = ui::layout_panels(kWidth, kHeight, 0, 1);
    return {static_cast<int>(layout.outliner.width) + 10, 40, static_cast<int>(layout.properties.x) - 10, kHeight - 60};
  }
  /// The pixels of the view that differ (by more than 30) between `a` and `b`.
  long changed(const render::Image& a, const render::Image& b) const {
    const Area v = view_area();
    long n = 0;
    for (int y = v.y0; y < v.y1; ++y)
      for (int x = v.x0; x < v.x1; ++x) n += difference(a.at(x, y), b.at(x, y)) > 30;
    return n;
  }
  render::Image shot(EditorProcess& editor, const std::string& name) {
    const std::string file = editor.screenshot();
    keep_shot(file, name);
    return render::read_png(file);
  }
  /// The mean colour difference over the view's inner part between `after` and `before` grown by
  /// `scale` about (cx, cy) (after(c + s d) against before(c + d)), sampled every other pixel.
  double zoom_error(const render::Image& before, const render::Image& after, double cx, double cy, double scale) const {
    const Area v = view_area();
    double sum = 0;
    long n = 0;
    for (int y = v.y0 + 20; y < v.y1 - 20; y += 2)
      for (int x = v.x0 + 20; x < v.x1 - 20; x += 2) {
        const int sx = static_cast<int>(std::lround(cx + (x - cx) / scale)), sy = static_cast<int>(std::lround(cy + (y - cy) / scale));
        if (sx < v.x0 || sy < v.y0 || sx >= v.x1 || sy >= v.y1) continue;
        sum += difference(after.at(x, y), before.at(sx, sy));
        ++n;
      }
    return n ? sum / n : 1e9;
  }
  /// The least zoom_error over the scales the wheel's three steps may give.
  double best_zoom_error(const render::Image& before, const render::Image& after, double cx, double cy) const {
    double best = 1e9;
    for (double s = 1.1; s < 1.9; s += 0.02) best = std::min(best, zoom_error(before, after, cx, cy, s));
    return best;
  }
};

TEST_F(NavigationWindow, FAndKeypadPeriodFrameTheSelectionHomeFramesAll) {
  auto editor = start();
  ShadowPanels shadow(rig_, kWidth, kHeight, true);
  const Rig& rig = shadow.workspace().state().rig();
  const Wrinkle& pip = rig.wrinkles[*rig.wrinkle_index("pip")];
  const auto at = item_rect(shadow, "Outliner", outliner_wrinkle_row(pip.name));
  ASSERT_TRUE(at) << "no row of pip in the Outliner";
  editor->click(static_cast<int>(at->centre_x()), static_cast<int>(at->centre_y()));
  const render::Image all = shot(*editor, "nav-all");
  editor->key("f");
  const render::Image framed = shot(*editor, "nav-framed-f");
  EXPECT_GT(changed(all, framed), 20000) << "F did not frame the selected wrinkle";
  // Nearer: the finger is wider in the picture, its skin (the warm colour, not the points' blue
  // or the grey ground) counted along the view's middle row.
  const auto skin_width = [&](const render::Image& image) {
    const Area v = view_area();
    int n = 0;
    for (int x = v.x0; x < v.x1; ++x) {
      const auto p = image.at(x, (v.y0 + v.y1) / 2);
      n += p[0] > 150 && p[0] > p[1] + 25 && p[1] > p[2];
    }
    return n;
  };
  EXPECT_GT(skin_width(framed), 1.15 * skin_width(all)) << "F did not come nearer";
  editor->key("Home");
  const render::Image again = shot(*editor, "nav-home");
  EXPECT_LT(changed(all, again), 200) << "Home did not frame all as at the start";
  editor->key("KP_Decimal");
  const render::Image keypad = shot(*editor, "nav-framed-keypad");
  EXPECT_LT(changed(framed, keypad), 200) << "the keypad's . did not frame the selection as F does";
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(NavigationWindow, TheKeypadsDigitsChooseTheViewsAsTheDigitsDo) {
  auto editor = start();
  for (const char* digit : {"3", "1", "4"}) {
    editor->key("5");
    const render::Image before = shot(*editor, std::string("nav-before-kp") + digit);
    editor->key(std::string("KP_") + digit);
    const render::Image keypad = shot(*editor, std::string("nav-kp") + digit);
    editor->key(digit);
    const render::Image key = shot(*editor, std::string("nav-key") + digit);
    EXPECT_GT(changed(before, keypad), 5000) << "KP_" << digit << " changed nothing";
    EXPECT_LT(changed(keypad, key), 200) << "KP_" << digit << " is not the view " << digit << " gives";
  }
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(NavigationWindow, TheWheelZoomsAboutThePointUnderTheCursor) {
  auto editor = start();
  editor->key("2");  // the back of the finger, upright in the view
  const render::Image before = shot(*editor, "nav-wheel-before");
  // A point on the finger well off the view's centre: the skin's leftmost column at a row above the middle.
  const Area v = view_area();
  const double cx = (v.x0 + v.x1) / 2.0, cy = (v.y0 + v.y1) / 2.0;
  const int y = static_cast<int>(cy) - (v.y1 - v.y0) / 5;
  const auto background = before.at(v.x0 + 2, y);
  int x = v.x0;
  while (x < v.x1 && difference(before.at(x, y), background) <= 40) ++x;
  ASSERT_LT(x, v.x1) << "no skin on row " << y;
  x += 6;  // on the skin
  ASSERT_GT(std::hypot(x - cx, y - cy), 80) << "the point is too near the centre to tell";
  xdotool("search --name 'handrig — finger.rig.json' mousemove --window %1 " + std::to_string(x) + " " + std::to_string(y) +
          " sleep 0.2 click 4 sleep 0.1 click 4 sleep 0.1 click 4");
  const render::Image after = shot(*editor, "nav-wheel-after");
  EXPECT_GT(changed(before, after), 5000) << "the wheel did not zoom";
  const double about_cursor = best_zoom_error(before, after, x, y), about_centre = best_zoom_error(before, after, cx, cy);
  EXPECT_LT(about_cursor, 0.6 * about_centre) << "the picture grew about the view's centre, not the cursor (errors " << about_cursor << ", "
                                              << about_centre << ")";
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

std::optional<ImVec2> item_centre(ShadowPanels& shadow, const char* window, ImGuiID id) {
  const auto r = item_rect(shadow, window, id);
  if (!r) return std::nullopt;
  return ImVec2{r->centre_x(), r->centre_y()};
}

TEST_F(NavigationWindow, TheViewTheDisplayAndTheRecentRigsAreKeptForTheNextRun) {
  const KeptConfig config(path("config"));
  const std::string settings = path("config") + "/handrig/settings.txt";
  render::Image chosen;
  {
    auto editor = start();
    editor->key("3");        // palm view
    editor->key("w");        // wireframe
    editor->key("shift+5");  // orthographic
    chosen = shot(*editor, "kept-before-quit");
    editor->key("ctrl+q");
    ASSERT_EQ(editor->wait_exit(), 0);
  }
  forget_shots();
  {
    auto editor = start();
    const render::Image reopened = shot(*editor, "kept-after-restart");
    EXPECT_LT(changed(chosen, reopened), 200) << "the view and the display were not kept";
    editor->key("ctrl+q");
    ASSERT_EQ(editor->wait_exit(), 0);
  }
  // Another rig: the File menu's Open recent lists the finger; a click opens it.
  std::filesystem::copy_file(rig_, dir_ / "other.rig.json");
  const std::string other = path("other.rig.json");
  const auto written = std::filesystem::last_write_time(settings);
  EditorProcess editor(other, kWidth, kHeight, path("editor-other.log"));
  ASSERT_TRUE(wait_until([&] { return std::filesystem::last_write_time(settings) != written; })) << "the editor kept no settings";
  ShadowPanels shadow(other, kWidth, kHeight, false);
  shadow.workspace().load_user_settings(settings);
  const auto file = item_centre(shadow, "##MainMenuBar", id_in("##MainMenuBar", {"##menubar", "File"}));
  ASSERT_TRUE(file);
  editor.click(static_cast<int>(file->x), static_cast<int>(file->y));
  shadow.click(*file);
  const auto recent = shadow.find("##Menu_00", "Open recent");
  ASSERT_TRUE(recent);
  editor.click(static_cast<int>(recent->x), static_cast<int>(recent->y));
  shadow.click(*recent);
  const std::string finger = std::filesystem::absolute(rig_).lexically_normal().string();
  const auto item = shadow.find("##Menu_01", finger.c_str());
  ASSERT_TRUE(item) << "Open recent does not list " << finger;
  keep_shot(editor.screenshot(), "kept-open-recent");
  editor.click(static_cast<int>(item->x), static_cast<int>(item->y));
  EXPECT_TRUE(wait_until([&] { return editor.title() == "handrig — finger.rig.json"; })) << "the recent rig did not open: " << editor.title();
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(), 0);
}

}  // namespace
}  // namespace handrig::ui_test
