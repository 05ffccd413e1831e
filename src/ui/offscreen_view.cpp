#include "ui/offscreen_view.h"

#include "render/offscreen.h"
#include "ui/editor_scene.h"

namespace handrig::ui {

render::Image render_view_offscreen(const editor::EditorState& state, const DisplaySettings& display) {
  EditorScene scene;
  return render::render_offscreen(scene.build(state, display), state.view.camera, state.view.viewport.width,
                                  state.view.viewport.height);
}

}  // namespace handrig::ui
