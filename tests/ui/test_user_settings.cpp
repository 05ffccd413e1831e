// The settings kept per user (src/ui/user_settings.h): display toggles, view and recent rigs
// round-trip through the file; bad lines are skipped; the Workspace applies and records them.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/rig_fixtures.h"
#include "ui/user_settings.h"
#include "ui/workspace.h"

namespace handrig::ui {
namespace {

TEST(UserSettings, RoundTripAndSkipWhatTheyDoNotKnow) {
  UserSettings s;
  s.display.xray = true;
  s.display.grid = false;
  s.view = view::NamedView::palm;
  add_recent(s, "/a/one.rig.json");
  add_recent(s, "/a/two.rig.json");
  add_recent(s, "/a/one.rig.json");
  EXPECT_EQ(s.recent, (std::vector<std::string>{"/a/one.rig.json", "/a/two.rig.json"}));
  const UserSettings back = parse_user_settings(user_settings_text(s));
  EXPECT_TRUE(back.display.xray);
  EXPECT_FALSE(back.display.grid);
  EXPECT_EQ(back.view, view::NamedView::palm);
  EXPECT_EQ(back.recent, s.recent);
  s.orthographic = true;
  s.panels = {.side = 312, .tools = 140, .display = 0};
  const UserSettings sized = parse_user_settings(user_settings_text(s));
  EXPECT_TRUE(sized.orthographic);
  EXPECT_EQ(sized.panels, s.panels);
  EXPECT_EQ(parse_user_settings("panels.side=-4\npanels.tools=12x\npanels.display=nan\n").panels, PanelSizes{});
  const UserSettings odd = parse_user_settings("display.xray=maybe\nfuture.key=1\nno equals sign\nview=sideways\ndisplay.cage=1\n");
  EXPECT_FALSE(odd.display.xray);
  EXPECT_TRUE(odd.display.cage);
  EXPECT_FALSE(odd.view);
  for (int k = 0; k < 12; ++k) add_recent(s, "/r/" + std::to_string(k) + ".rig.json");
  EXPECT_EQ(s.recent.size(), UserSettings::kMaxRecent);
  EXPECT_EQ(s.recent.front(), "/r/11.rig.json");
}

TEST(UserSettings, AWorkspaceAppliesThemAndKeepsTheNewestRig) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "handrig-settings-test";
  std::filesystem::remove_all(dir);
  const std::string path = (dir / "handrig" / "settings.txt").string();
  {
    Workspace w = Workspace::open(testing::kFingerRig);
    w.set_viewport({400, 400});
    w.load_user_settings(path);  // none yet: the defaults
    EXPECT_FALSE(w.display.xray);
    w.display.xray = true;
    w.set_view(view::NamedView::back);
    w.toggle_orthographic();
    w.panel_sizes = {.side = 330, .tools = 0, .display = 250};
    w.keep_user_settings(testing::kFingerRig);
  }
  Workspace again = Workspace::open(testing::kFingerRig);
  again.set_viewport({400, 400});
  again.load_user_settings(path);
  EXPECT_TRUE(again.display.xray);
  EXPECT_EQ(again.state().view.named_view, view::NamedView::back);
  EXPECT_TRUE(again.state().view.camera.orthographic) << "the projection is kept";
  EXPECT_EQ(again.panel_sizes, (PanelSizes{.side = 330, .tools = 0, .display = 250})) << "the panel layout is kept";
  ASSERT_FALSE(again.settings.recent.empty());
  EXPECT_EQ(again.settings.recent.front(), std::filesystem::absolute(testing::kFingerRig).lexically_normal().string());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace handrig::ui

namespace handrig::ui {
namespace {

TEST(PanelLayout, DraggedSizesAreKeptWithinRoomForEveryPanelAndTheView) {
  const PanelLayout plain = layout_panels(1280, 800, 20, 1);
  const PanelLayout wide = layout_panels(1280, 800, 20, 1, {.side = 400, .tools = 300, .display = 250});
  EXPECT_EQ(wide.tools.width, 400);
  EXPECT_EQ(wide.properties.width, 400) << "both columns alike: the free middle stays centred";
  EXPECT_EQ(wide.properties.x, 880);
  EXPECT_EQ(wide.tools.height, 300);
  EXPECT_EQ(wide.outliner.y, 320);
  EXPECT_EQ(wide.display.height, 250);
  EXPECT_LT(wide.free_fraction, plain.free_fraction);
  const PanelLayout huge = layout_panels(1280, 800, 20, 1, {.side = 5000, .tools = 5000, .display = 1});
  EXPECT_LE(huge.tools.width, 1280 * 0.4f);
  EXPECT_GE(huge.outliner.height, 80);
  EXPECT_GE(huge.display.height, 60);
  // What a drag of each panel's inner edge sets.
  const float column = plain.tools.height + plain.outliner.height;
  EXPECT_EQ(resized({}, PanelRole::outliner, plain.outliner, 300, plain.outliner.height, column).side, 300);
  EXPECT_EQ(resized({}, PanelRole::outliner, plain.outliner, plain.outliner.width, 400, column).tools, column - 400);
  EXPECT_EQ(resized({}, PanelRole::properties, plain.properties, plain.properties.width, 500, column).display, column - 500);
  EXPECT_EQ(resized({}, PanelRole::display, plain.display, plain.display.width, 150, column).display, 150);
}

}  // namespace
}  // namespace handrig::ui
