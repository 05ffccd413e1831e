#pragma once
// A headless OpenGL 3.3 core context from Mesa's OSMesa (software, no display, no EGL device): the
// fallback when EGL surfaceless is unavailable. libOSMesa is opened with dlopen and all GL calls go
// through this context's glad table (OSMesaGetProcAddress): libOSMesa exports the whole GL API
// itself and must not be linked, or its symbols would bind to EGL's and the other way round. The
// only file that calls OSMesa.
#include <memory>

#include "render/gl_context.h"

namespace handrig::render {

/// Opens libOSMesa and creates and makes current a 3.3 core context; throws GlError naming the
/// library and the failing step (e.g. "install libosmesa6" when it is missing).
std::unique_ptr<GlContext> create_osmesa_context();

}  // namespace handrig::render
