#pragma once
// How the script runner's `screenshot` renders: an interface the app implements with the renderer
// (src/render), so the editor itself stays free of GL.
#include <string>

#include "editor/editor_state.h"

namespace handrig::editor {

class ScreenshotRenderer {
 public:
  virtual ~ScreenshotRenderer() = default;
  /// Renders `state` as its viewport shows it (camera, viewport size, posed skin, control points,
  /// wrinkles, skeleton, selection) into the PNG file `path`. Throws InputError on failure.
  virtual void render(const EditorState& state, const std::string& path) = 0;
};

}  // namespace handrig::editor
