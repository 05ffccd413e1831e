#pragma once
// Editor scripts (README "Scripting"): editor commands, one per line, run headless through the
// same Editor the window drives. Blank lines and `#` comments are skipped; the first line that
// fails stops the script with "SCRIPT:LINE: message".
#include <ostream>
#include <string>

#include "editor/editor.h"
#include "editor/screenshot_renderer.h"
#include "editor/script_words.h"

namespace handrig::editor {

class ScriptRunner {
 public:
  /// Runs on `editor`, writing notes and `print` output to `out`. Relative paths in the script
  /// resolve against `folder` (the script file's folder). `renderer` draws `screenshot`s; null:
  /// a screenshot line fails saying screenshots are not available.
  ScriptRunner(Editor& editor, std::ostream& out, std::string folder, ScreenshotRenderer* renderer);

  /// Runs one line. Throws InputError with the message alone (no file or line number).
  void run_line(const std::string& line);
  /// Runs each line of `text` in turn; the first failing one throws InputError
  /// "NAME:LINE: message" (`name`: the script as the user named it; lines count from 1).
  void run(const std::string& text, const std::string& name);

 private:
  struct Entry;
  static const Entry kCommands[];

  void note(const std::string& text);
  std::string resolve(const std::string& path) const;

  void size(const ScriptArgs& args);
  void view(const ScriptArgs& args);
  void orbit(const ScriptArgs& args);
  void tool(const ScriptArgs& args);
  void pick(const ScriptArgs& args);
  void spawn(const ScriptArgs& args);
  void select(const ScriptArgs& args);
  void remove(const ScriptArgs& args);
  void move(const ScriptArgs& args);
  void kind(const ScriptArgs& args);
  void weight(const ScriptArgs& args);
  void wrinkle(const ScriptArgs& args);
  void joint(const ScriptArgs& args);
  void pose(const ScriptArgs& args);
  void degree(const ScriptArgs& args);
  void fit_skeleton(const ScriptArgs& args);
  void autorig(const ScriptArgs& args);
  void morph(const ScriptArgs& args);
  void undo(const ScriptArgs& args);
  void redo(const ScriptArgs& args);
  void save(const ScriptArgs& args);
  void screenshot(const ScriptArgs& args);
  void print(const ScriptArgs& args);

  Editor& editor_;
  std::ostream& out_;
  std::string folder_;
  ScreenshotRenderer* renderer_;
};

/// Reads the script file `path` and runs it with relative paths resolved against its folder.
/// Throws InputError for an unreadable file or the first failing line.
void run_script_file(Editor& editor, const std::string& path, std::ostream& out, ScreenshotRenderer* renderer);

}  // namespace handrig::editor
