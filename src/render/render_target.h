#pragma once
// Where the renderer draws: a multisampled framebuffer (RGBA8 colour, 24-bit depth) resolved into a
// single-sample one, which is read back for capture or copied to a window.
#include <glad/gl.h>

#include "render/gl_objects.h"
#include "render/image.h"

namespace handrig::render {

class RenderTarget {
 public:
  /// `samples` per pixel wanted; fewer when the driver offers fewer.
  RenderTarget(const GladGLContext& gl, int samples = 4);

  /// (Re)allocates the attachments when the size changes; throws GlError when the framebuffer is
  /// incomplete or the size exceeds the driver's limit.
  void resize(int width, int height);
  /// Binds the multisampled framebuffer for drawing and sets the viewport to all of it.
  void bind() const;
  /// Resolves the samples into the single-sample framebuffer: all of them, or the pixels
  /// [x0, x1) x [y0, y1) (GL's rows, from the bottom).
  void resolve() const { resolve(0, 0, width_, height_); }
  void resolve(int x0, int y0, int x1, int y1) const;
  /// The resolved pixels, row 0 at the top.
  Image read() const;
  /// Copies the resolved pixels into the default framebuffer (a window's back buffer) of size
  /// `width` x `height`, scaling if it differs.
  void blit_to_default(int width, int height) const;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  const GladGLContext& gl_;
  int samples_;
  int width_ = 0, height_ = 0;
  GlFramebuffer multisampled_, resolved_;
  GlRenderbuffer ms_color_, ms_depth_, resolved_color_;
};

}  // namespace handrig::render
