// GLFW window and context: 3.3 core, forward compatible, GL loaded through glfwGetProcAddress into
// this window's glad table. Failures are explained with glfwGetError's description.
#include "render/glfw_window.h"

#include <glad/gl.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

namespace handrig::render {
namespace {

/// GLFW's description of its last error on this thread.
std::string last_glfw_error() {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  return std::string(description ? description : "no description") + ", GLFW error " + std::to_string(code);
}

}  // namespace

GlfwWindow::GlfwWindow(const WindowOptions& options) {
  if (!glfwInit())
    throw GlError("no X display: GLFW could not start (" + last_glfw_error() +
                  "); run under xvfb-run, or use `handrig render` to render without a window");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string reason = last_glfw_error();
    glfwTerminate();
    throw GlError("cannot open a window with OpenGL 3.3 core (" + reason + ")");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(options.vsync ? 1 : 0);
  gl_ = std::make_unique<GladGLContext>();
  if (!gladLoadGLContext(gl_.get(), glfwGetProcAddress) || !gl_->VERSION_3_3) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw GlError("the window's context does not provide OpenGL 3.3 core functions");
  }
}

GlfwWindow::~GlfwWindow() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwWindow::make_current() { glfwMakeContextCurrent(window_); }
const GladGLContext& GlfwWindow::gl() const { return *gl_; }
std::string GlfwWindow::description() const { return "GLFW window: " + describe_gl(*gl_); }

void GlfwWindow::framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }
void GlfwWindow::swap_buffers() { glfwSwapBuffers(window_); }
bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_); }

}  // namespace handrig::render
