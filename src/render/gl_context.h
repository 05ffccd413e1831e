#pragma once
// The narrow interface between the renderer and whoever owns an OpenGL 3.3 core context: EGL
// surfaceless, OSMesa, or a GLFW window. The renderer draws into whatever context it is handed; it
// calls GL only through the context's function table (a glad loader filled with that context's
// GetProcAddress), never through libGL's exported symbols.
#include <stdexcept>
#include <string>

struct GladGLContext;  // glad's per-context function table (glad/gl.h, generated at build time)

namespace handrig::render {

/// A GL context could not be made, or GL failed (a shader that does not compile, an incomplete
/// framebuffer). The message says what failed and what to try.
class GlError : public std::runtime_error {
 public:
  explicit GlError(const std::string& message) : std::runtime_error(message) {}
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Makes this context current on the calling thread.
  virtual void make_current() = 0;
  /// The GL 3.3 core functions of this context; valid while it lives.
  virtual const GladGLContext& gl() const = 0;
  /// E.g. "EGL surfaceless: 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string description() const = 0;
};

/// "GL_VERSION, GL_RENDERER" of the current context, for description().
std::string describe_gl(const GladGLContext& gl);

}  // namespace handrig::render
