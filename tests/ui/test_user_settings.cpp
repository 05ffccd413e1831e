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
    w.keep_user_settings(testing::kFingerRig);
  }
  Workspace again = Workspace::open(testing::kFingerRig);
  again.set_viewport({400, 400});
  again.load_user_settings(path);
  EXPECT_TRUE(again.display.xray);
  EXPECT_EQ(again.state().view.named_view, view::NamedView::back);
  ASSERT_FALSE(again.settings.recent.empty());
  EXPECT_EQ(again.settings.recent.front(), std::filesystem::absolute(testing::kFingerRig).lexically_normal().string());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace handrig::ui
