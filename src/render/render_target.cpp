// The multisampled render target and its resolve.
#include "render/render_target.h"

#include <algorithm>
#include <string>

#include "render/gl_context.h"

namespace handrig::render {

RenderTarget::RenderTarget(const GladGLContext& gl, int samples)
    : gl_(gl), multisampled_(gl), resolved_(gl), ms_color_(gl), ms_depth_(gl), resolved_color_(gl) {
  GLint max_samples = 1;
  gl_.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(samples, 1, std::max(1, static_cast<int>(max_samples)));
}

void RenderTarget::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  GLint max_size = 0;
  gl_.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width <= 0 || height <= 0 || width > max_size || height > max_size)
    throw GlError("cannot render " + std::to_string(width) + "x" + std::to_string(height) +
                  " pixels: each side must be in [1, " + std::to_string(max_size) + "]");

  gl_.BindRenderbuffer(GL_RENDERBUFFER, ms_color_.id());
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, ms_depth_.id());
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width, height);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, multisampled_.id());
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms_color_.id());
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, ms_depth_.id());
  if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("the multisampled framebuffer (" + std::to_string(samples_) + " samples) is incomplete");

  gl_.BindRenderbuffer(GL_RENDERBUFFER, resolved_color_.id());
  gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, resolved_.id());
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved_color_.id());
  if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("the resolve framebuffer is incomplete");
  width_ = width;
  height_ = height;
}

void RenderTarget::bind() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, multisampled_.id());
  gl_.Viewport(0, 0, width_, height_);
}

void RenderTarget::resolve(int x0, int y0, int x1, int y1) const {
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, multisampled_.id());
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_.id());
  gl_.BlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

Image RenderTarget::read() const {
  Image image(width_, height_);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolved_.id());
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  // GL's rows run bottom-up; the image's top-down.
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  for (int y = 0; y < height_ / 2; ++y)
    std::swap_ranges(image.rgba.begin() + y * row, image.rgba.begin() + (y + 1) * row,
                     image.rgba.begin() + (height_ - 1 - y) * row);
  return image;
}

void RenderTarget::blit_to_default(int width, int height) const {
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolved_.id());
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  // Nearest when the sizes agree: a plain copy (cheaper on a CPU rasteriser), the same pixels.
  const GLenum filter = width == width_ && height == height_ ? GL_NEAREST : GL_LINEAR;
  gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width, height, GL_COLOR_BUFFER_BIT, filter);
}

}  // namespace handrig::render
