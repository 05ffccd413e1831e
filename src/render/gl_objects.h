#pragma once
// Owners of GL object names (buffers, vertex arrays, framebuffers, renderbuffers, textures), deleted through
// the context's function table when the owner goes. The context must be current and alive.
#include <utility>

#include <glad/gl.h>

namespace handrig::render {

enum class GlObjectKind { buffer, vertex_array, framebuffer, renderbuffer, texture };

template <GlObjectKind Kind>
class GlObject {
 public:
  explicit GlObject(const GladGLContext& gl) : gl_(&gl) {
    if constexpr (Kind == GlObjectKind::buffer) gl.GenBuffers(1, &id_);
    if constexpr (Kind == GlObjectKind::vertex_array) gl.GenVertexArrays(1, &id_);
    if constexpr (Kind == GlObjectKind::framebuffer) gl.GenFramebuffers(1, &id_);
    if constexpr (Kind == GlObjectKind::renderbuffer) gl.GenRenderbuffers(1, &id_);
    if constexpr (Kind == GlObjectKind::texture) gl.GenTextures(1, &id_);
  }
  ~GlObject() { reset(); }
  GlObject(GlObject&& o) noexcept : gl_(o.gl_), id_(std::exchange(o.id_, 0)) {}
  GlObject& operator=(GlObject&& o) noexcept {
    if (this != &o) {
      reset();
      gl_ = o.gl_;
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  GLuint id() const { return id_; }

 private:
  void reset() {
    if (!id_) return;
    if constexpr (Kind == GlObjectKind::buffer) gl_->DeleteBuffers(1, &id_);
    if constexpr (Kind == GlObjectKind::vertex_array) gl_->DeleteVertexArrays(1, &id_);
    if constexpr (Kind == GlObjectKind::framebuffer) gl_->DeleteFramebuffers(1, &id_);
    if constexpr (Kind == GlObjectKind::renderbuffer) gl_->DeleteRenderbuffers(1, &id_);
    if constexpr (Kind == GlObjectKind::texture) gl_->DeleteTextures(1, &id_);
    id_ = 0;
  }

  const GladGLContext* gl_;
  GLuint id_ = 0;
};

using GlBuffer = GlObject<GlObjectKind::buffer>;
using GlVertexArray = GlObject<GlObjectKind::vertex_array>;
using GlFramebuffer = GlObject<GlObjectKind::framebuffer>;
using GlRenderbuffer = GlObject<GlObjectKind::renderbuffer>;
using GlTexture = GlObject<GlObjectKind::texture>;

}  // namespace handrig::render
