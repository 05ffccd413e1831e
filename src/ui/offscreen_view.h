#pragma once
// What the editor window would show in its 3D view, rendered without a display (EGL surfaceless
// or OSMesa): for `handrig` started where there is no X server.
#include "editor/editor_state.h"
#include "render/image.h"
#include "ui/display_settings.h"

namespace handrig::ui {

/// The state's posed rig from its camera, at its viewport's size, with `display`'s layers.
/// Throws render::GlError when no headless context can be made.
render::Image render_view_offscreen(const editor::EditorState& state, const DisplaySettings& display = {});

}  // namespace handrig::ui
