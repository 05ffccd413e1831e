// `handrig [RIG.json] [--size WxH]`: the editor window on a rig, or without a display a picture of
// what it would show.
#include "app/command_editor.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/bundled_rig.h"
#include "app/command_line.h"
#include "dffd/error.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "ui/editor_window.h"
#include "ui/offscreen_view.h"
#include "ui/workspace.h"

namespace handrig::app {
namespace {
namespace fs = std::filesystem;

constexpr const char* kUsage = "usage: handrig [RIG.json] [--size WxH]\n";

const CommandSyntax kSyntax{"", kUsage, "", {{"size", true}}, {}, 1};

struct WindowSize {
  int width = 1280;
  int height = 800;
};

WindowSize window_size(const std::string& text) {
  const auto size = parse_size(text, 64, 16384);
  if (!size)
    throw UsageError("--size " + text + ": expected WIDTHxHEIGHT in screen pixels, each 64 to 16384, e.g. 1280x800", kUsage);
  return {size->first, size->second};
}

bool have_display() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"})
    if (const char* value = std::getenv(name); value && *value) return true;
  return false;
}

/// Renders the editor's view headless into the temporary folder and says where it went.
int render_instead(ui::Workspace& workspace, WindowSize size, const std::string& why) {
  workspace.set_viewport({size.width, size.height});
  const std::string name = fs::path(workspace.state().document().path).stem().stem().string();
  const fs::path out = fs::temp_directory_path() / ("handrig-" + name + ".png");
  try {
    render::write_png(ui::render_view_offscreen(workspace.state(), workspace.display), out.string());
  } catch (const render::GlError& e) {
    throw InputError("handrig: " + why + ", and rendering without one failed too: " + e.what());
  }
  std::cerr << "handrig: " << why << ": the editor needs a window; rendered what it would show to " << out.string()
            << " instead (run under xvfb-run for the window, or use `handrig render` for pictures)\n";
  return 0;
}

}  // namespace

bool is_editor_invocation(std::span<const std::string> args) {
  return args.empty() || args[0].ends_with(".json") || args[0] == "--size";
}

int run_editor(std::span<const std::string> args) {
  const ParsedArgs parsed = *parse_command(args, kSyntax);  // no --help: always parsed
  const WindowSize size = parsed.value("size") ? window_size(*parsed.value("size")) : WindowSize{};
  const std::optional<std::string> rig = parsed.positionals.empty() ? bundled_rig() : std::optional(parsed.positionals[0]);
  if (!rig) throw UsageError("the bundled rig assets/hand.rig.json is not there: give RIG.json", kUsage);

  ui::Workspace workspace = ui::Workspace::open(*rig, {.viewport = {size.width, size.height}});
  if (const std::optional<std::string> bundled = bundled_rig())
    workspace.pose_library = (std::filesystem::path(*bundled).parent_path() / "poses").string();
  if (!have_display()) return render_instead(workspace, size, "no display (DISPLAY is not set)");
  std::optional<ui::EditorWindow> window;
  try {
    window.emplace(ui::EditorWindowOptions{size.width, size.height});
  } catch (const render::GlError& e) {
    return render_instead(workspace, size, std::string("no window: ") + e.what());
  }
  workspace.load_user_settings(ui::user_settings_path());
  workspace.keep_user_settings(*rig);
  return window->run(workspace);
}

}  // namespace handrig::app
