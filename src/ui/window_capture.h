#pragma once
// Reading back what the window shows (the 3D view and the panels over it) for screenshots.
#include "render/gl_context.h"
#include "render/image.h"

namespace handrig::ui {

/// The back buffer of the current context's default framebuffer, `width` x `height`, as an
/// image with row 0 at the top. Call after drawing and before swapping.
render::Image capture_back_buffer(const GladGLContext& gl, int width, int height);

}  // namespace handrig::ui
