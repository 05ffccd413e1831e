// `handrig script SCRIPT.txt [RIG.json]`: runs editor commands headless (README, Scripting).
#include <iostream>
#include <optional>

#include "app/bundled_rig.h"
#include "app/command_line.h"
#include "app/commands.h"
#include "dffd/error.h"
#include "editor/document_files.h"
#include "editor/editor.h"
#include "editor/script_runner.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "ui/offscreen_view.h"

namespace handrig::app {
namespace {

constexpr const char* kUsage = "usage: handrig script SCRIPT.txt [RIG.json]\n";

constexpr const char* kHelp =
    "Runs editor commands from SCRIPT.txt, one per line (# starts a comment), on RIG.json or, without\n"
    "it, on the bundled rig (assets/hand.rig.json). Every command goes through the editor's own\n"
    "command layer, with undo; relative paths in the script are relative to the script's folder.\n"
    "The first line that fails stops the script: \"SCRIPT.txt:LINE: message\", exit status 1.\n"
    "The commands are listed in the README, section Scripting.\n";

const CommandSyntax kSyntax{"script", kUsage, kHelp, {}, {"SCRIPT.txt"}, 1};

/// `screenshot PATH`: what the window's view would show, rendered without a display.
class OffscreenScreenshots : public editor::ScreenshotRenderer {
 public:
  void render(const editor::EditorState& state, const std::string& path) override {
    try {
      render::write_png(ui::render_view_offscreen(state), path);
    } catch (const render::GlError& e) {
      throw InputError(std::string("screenshot: cannot render: ") + e.what());
    }
  }
};

int run_script(std::span<const std::string> args) {
  const std::optional<ParsedArgs> found = parse_command(args, kSyntax);
  if (!found) return 0;  // --help
  const ParsedArgs& parsed = *found;
  std::optional<std::string> rig = parsed.positionals.size() == 2 ? std::optional(parsed.positionals[1]) : bundled_rig();
  if (!rig)
    throw UsageError("script: needs a rig: give RIG.json (the bundled assets/hand.rig.json is not there)", kUsage);
  if (const std::optional<std::string> autosave = editor::newer_autosave(*rig))
    std::cerr << "handrig: note: " << *autosave << " is newer than " << *rig
              << " (the editor would offer to recover it); the script uses " << *rig << "\n";
  editor::Editor editor(editor::open_document(*rig));
  OffscreenScreenshots screenshots;
  editor::run_script_file(editor, parsed.positionals[0], std::cout, &screenshots);
  return 0;
}

}  // namespace

const Command kScriptCommand{"script", "handrig script SCRIPT.txt [RIG.json]", "run editor commands from a script", run_script};

}  // namespace handrig::app
