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

/// What one frame of the window cost, milliseconds, each part finished on the GPU (glFinish)
/// before its stamp: `scene` building the render::Scene from the state; the renderer's `normals`
/// (recomputed where the skin moved), `upload` (positions, normals, heat) and `draw` (the 3D view,
/// only the pixels that changed: `drawn_fraction` of them), `present` copying it into the window,
/// `ui` the panels and ImGui's drawing, `swap` the buffer swap, `total` all of the frame.
struct FrameBreakdown {
  double scene = 0, normals = 0, upload = 0, draw = 0, present = 0, ui = 0, swap = 0, total = 0;
  double drawn_fraction = 0, triangles_fraction = 0;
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
  /// One frame as run() draws it (events polled, input handled, panels, scene, 3D view, swap),
  /// timed part by part (the window loop's benchmark, tests/bench/bench_window.cpp).
  FrameBreakdown timed_frame(Workspace& workspace);

 private:
  struct Parts;
  void frame(Workspace& workspace, FrameBreakdown* breakdown = nullptr);
  std::unique_ptr<Parts> parts_;
};

}  // namespace handrig::ui
