#include "ui/user_settings.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mesh/atomic_file.h"

namespace handrig::ui {
namespace {

struct Toggle {
  const char* key;
  bool DisplaySettings::*field;
};

constexpr Toggle kToggles[] = {
    {"display.skin", &DisplaySettings::skin},         {"display.wireframe", &DisplaySettings::wireframe},
    {"display.xray", &DisplaySettings::xray},         {"display.controls", &DisplaySettings::controls},
    {"display.wrinkles", &DisplaySettings::wrinkles}, {"display.skeleton", &DisplaySettings::skeleton},
    {"display.cage", &DisplaySettings::cage},         {"display.unassigned", &DisplaySettings::unassigned},
    {"display.grid", &DisplaySettings::grid},         {"display.heat", &DisplaySettings::heat},
    {"display.texture", &DisplaySettings::texture},
    {"display.only_wrinkle", &DisplaySettings::only_wrinkle}, {"display.influence", &DisplaySettings::influence},
    {"display.legend", &DisplaySettings::legend},
};

constexpr const char* kPanelKeys[] = {"panels.side", "panels.tools", "panels.display"};

/// The size `key` names in `panels`, or null.
float* panel_size(PanelSizes& panels, const std::string& key) {
  if (key == kPanelKeys[0]) return &panels.side;
  if (key == kPanelKeys[1]) return &panels.tools;
  if (key == kPanelKeys[2]) return &panels.display;
  return nullptr;
}

}  // namespace

std::string user_settings_path() {
  namespace fs = std::filesystem;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return (fs::path(xdg) / "handrig" / "settings.txt").string();
  if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".config" / "handrig" / "settings.txt").string();
  return {};
}

UserSettings parse_user_settings(const std::string& text) {
  UserSettings settings;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "recent") {
      if (!value.empty() && settings.recent.size() < UserSettings::kMaxRecent &&
          std::find(settings.recent.begin(), settings.recent.end(), value) == settings.recent.end())
        settings.recent.push_back(value);
    } else if (key == "view") {
      settings.view = view::parse_named_view(value);
    } else if (key == "view.orthographic") {
      if (value == "0" || value == "1") settings.orthographic = value == "1";
    } else if (float* size = panel_size(settings.panels, key)) {
      char* end = nullptr;
      const float v = std::strtof(value.c_str(), &end);
      if (!value.empty() && end && *end == '\0' && std::isfinite(v) && v >= 0 && v < 1e5f) *size = v;
    } else {
      for (const Toggle& t : kToggles)
        if (key == t.key && (value == "0" || value == "1")) settings.display.*t.field = value == "1";
    }
  }
  return settings;
}

std::string user_settings_text(const UserSettings& settings) {
  std::string text = "# handrig user settings (the editor rewrites this file)\n";
  for (const Toggle& t : kToggles) text += std::string(t.key) + "=" + (settings.display.*t.field ? "1" : "0") + "\n";
  if (settings.view) text += "view=" + view::to_string(*settings.view) + "\n";
  text += std::string("view.orthographic=") + (settings.orthographic ? "1" : "0") + "\n";
  PanelSizes panels = settings.panels;
  for (const char* key : kPanelKeys)
    if (const float v = *panel_size(panels, key); v > 0) text += std::string(key) + "=" + std::to_string(static_cast<int>(std::lround(v))) + "\n";
  for (const std::string& r : settings.recent) text += "recent=" + r + "\n";
  return text;
}

UserSettings read_user_settings(const std::string& path) {
  std::ifstream in(path);
  if (path.empty() || !in) return {};
  std::stringstream text;
  text << in.rdbuf();
  return parse_user_settings(text.str());
}

void save_user_settings(const std::string& path, const UserSettings& settings) {
  std::error_code ignored;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ignored);
  write_atomically(path, user_settings_text(settings));
}

void add_recent(UserSettings& settings, const std::string& path) {
  const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
  std::erase(settings.recent, absolute);
  settings.recent.insert(settings.recent.begin(), absolute);
  if (settings.recent.size() > UserSettings::kMaxRecent) settings.recent.resize(UserSettings::kMaxRecent);
}

}  // namespace handrig::ui
