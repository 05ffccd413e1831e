// Choosing the headless backend and rendering frames with it.
#include "render/offscreen.h"

#include <glad/gl.h>

#include <cstdlib>

#include "render/egl_context.h"
#include "render/osmesa_context.h"

namespace handrig::render {

std::string to_string(Backend backend) {
  switch (backend) {
    case Backend::automatic: return "auto";
    case Backend::egl: return "egl";
    case Backend::osmesa: return "osmesa";
  }
  return "auto";
}

Backend backend_from_environment() {
  const char* value = std::getenv("HANDRIG_GL_BACKEND");
  const std::string v = value ? value : "";
  if (v.empty() || v == "auto") return Backend::automatic;
  if (v == "egl") return Backend::egl;
  if (v == "osmesa") return Backend::osmesa;
  throw GlError("HANDRIG_GL_BACKEND=" + v + " is not a backend: use egl, osmesa or auto (or leave it unset)");
}

std::unique_ptr<GlContext> create_offscreen_context(Backend backend) {
  if (backend == Backend::automatic) backend = backend_from_environment();
  if (backend == Backend::egl) return create_egl_context();
  if (backend == Backend::osmesa) return create_osmesa_context();
  std::string reasons;
  try {
    return create_egl_context();
  } catch (const GlError& e) {
    reasons = e.what();
  }
  try {
    return create_osmesa_context();
  } catch (const GlError& e) {
    throw GlError("no headless OpenGL 3.3 core context: EGL: " + reasons + "; OSMesa: " + e.what());
  }
}

OffscreenRenderer::OffscreenRenderer(Backend backend) : context_(create_offscreen_context(backend)) {
  context_->make_current();
  renderer_ = std::make_unique<Renderer>(*context_);
}

OffscreenRenderer::~OffscreenRenderer() {
  context_->make_current();
  renderer_.reset();
}

Image OffscreenRenderer::render(const Scene& scene, const view::Camera& camera, int width, int height) {
  context_->make_current();
  renderer_->draw(scene, camera, width, height);
  return renderer_->capture();
}

std::string OffscreenRenderer::description() const { return context_->description(); }

Image render_offscreen(const Scene& scene, const view::Camera& camera, int width, int height, Backend backend) {
  return OffscreenRenderer(backend).render(scene, camera, width, height);
}

}  // namespace handrig::render
