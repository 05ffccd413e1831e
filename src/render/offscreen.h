#pragma once
// Rendering without a display: EGL surfaceless first, OSMesa as fallback, or the one named by the
// environment variable HANDRIG_GL_BACKEND=egl|osmesa. What `handrig render`, the script runner's
// screenshots and the render tests use.
#include <memory>
#include <string>
#include <string_view>

#include "render/gl_context.h"
#include "render/image.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "view/camera.h"

namespace handrig::render {

enum class Backend {
  automatic,  ///< HANDRIG_GL_BACKEND if set, else EGL, then OSMesa
  egl,
  osmesa,
};

/// "auto", "egl", "osmesa".
std::string to_string(Backend backend);
/// The backend HANDRIG_GL_BACKEND names (automatic when unset or empty); throws GlError for any
/// other value, listing the valid ones.
Backend backend_from_environment();

/// A current headless context of `backend`. Automatic tries the environment's choice or EGL then
/// OSMesa; when none works the GlError quotes every reason.
std::unique_ptr<GlContext> create_offscreen_context(Backend backend = Backend::automatic);

/// A headless context and a renderer in it, for many frames (batch rendering, tests).
class OffscreenRenderer {
 public:
  explicit OffscreenRenderer(Backend backend = Backend::automatic);
  ~OffscreenRenderer();

  /// Draws `scene` seen by `camera` at `width` x `height` pixels and returns the frame.
  Image render(const Scene& scene, const view::Camera& camera, int width, int height);

  /// E.g. "EGL surfaceless: 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (...)".
  std::string description() const;
  Renderer& renderer() { return *renderer_; }

 private:
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Renderer> renderer_;
};

/// One frame in a fresh context: `width` x `height` RGBA8, row 0 at the top.
Image render_offscreen(const Scene& scene, const view::Camera& camera, int width, int height,
                       Backend backend = Backend::automatic);

}  // namespace handrig::render
