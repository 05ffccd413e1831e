#pragma once
// The editor's window: a GLFW window with an OpenGL 3.3 core context, Dear ImGui panels over the
// 3D view, the input mapped to the workspace. It draws only when something happened (input, a
// resize, a message), so an idle editor costs nothing. Every exception an action, a key
// or a click raises is caught here and shown in the error modal; the window never dies of one.
#include <memory>
#include <string>

#include "ui/workspace.h"

namespace handrig::ui {

struct EditorWindowOptions {
  int width = 1280;  ///< screen coordinates
  int height = 800;
};

class EditorWindow {
 public:
  /// Opens the window; throws render::GlError when there is no display or no GL 3.3 core.
  explicit EditorWindow(const EditorWindowOptions& options = {});
  ~EditorWindow();
  EditorWindow(const EditorWindow&) = delete;
  EditorWindow& operator=(const EditorWindow&) = delete;

  /// Runs the editor on `workspace` until the user quits (Ctrl+Q, File > Quit, the close button;
  /// unsaved changes are asked about first). Returns the exit status, 0.
  int run(Workspace& workspace);

 private:
  struct Parts;
  void frame(Workspace& workspace);
  std::unique_ptr<Parts> parts_;
};

}  // namespace handrig::ui
