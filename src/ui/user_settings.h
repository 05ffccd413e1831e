#pragma once
// What the window keeps per user between runs: the display toggles, the named view, the recent
// rigs (newest first, at most kMaxRecent), the projection, the panels' sizes. A plain text file,
// one `key=value` a line (`display.xray=1`, `view=palm`, `view.orthographic=1`,
// `panels.side=320`, `recent=/home/me/hand.rig.json`), in
// $XDG_CONFIG_HOME/handrig/settings.txt or ~/.config/handrig/settings.txt. Unknown keys and bad
// values are skipped (a newer or hand-edited file never stops the editor); a file that cannot be
// read gives the defaults.
#include <optional>
#include <string>
#include <vector>

#include "ui/display_settings.h"
#include "ui/panel_layout.h"
#include "view/camera.h"

namespace handrig::ui {

struct UserSettings {
  static constexpr std::size_t kMaxRecent = 8;
  DisplaySettings display;
  std::optional<view::NamedView> view;
  bool orthographic = false;
  PanelSizes panels;  ///< ImGui units, 0: the default
  std::vector<std::string> recent;  ///< absolute paths, newest first, unique
};

/// The settings file's path, "" when neither XDG_CONFIG_HOME nor HOME is set.
std::string user_settings_path();
UserSettings parse_user_settings(const std::string& text);
std::string user_settings_text(const UserSettings& settings);
/// Reads `path` (defaults when it is missing or unreadable).
UserSettings read_user_settings(const std::string& path);
/// Writes `path`, making its folder; throws InputError when it cannot.
void save_user_settings(const std::string& path, const UserSettings& settings);
/// `path` (made absolute) first in the recent list, once, the list cut to kMaxRecent.
void add_recent(UserSettings& settings, const std::string& path);

}  // namespace handrig::ui
