#pragma once
// A headless OpenGL 3.3 core context on EGL's surfaceless platform (Mesa; no display, no
// pbuffer): the renderer draws into its own framebuffer object. The only file that calls EGL.
#include <memory>

#include "render/gl_context.h"

namespace handrig::render {

/// Creates and makes current an EGL surfaceless 3.3 core context; throws GlError saying which
/// step failed (no EGL device, no 3.3 core support) and suggesting HANDRIG_GL_BACKEND=osmesa.
std::unique_ptr<GlContext> create_egl_context();

}  // namespace handrig::render
