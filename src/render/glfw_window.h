#pragma once
// A GLFW window with an OpenGL 3.3 core context, for the editor. The only file that calls GLFW's
// context functions (the ui layer handles its events through handle()). GLFW 3.3 needs an X server
// (or Xvfb); without one the constructor throws.
#include <memory>
#include <string>

#include "render/gl_context.h"

struct GLFWwindow;

namespace handrig::render {

struct WindowOptions {
  std::string title = "handrig";
  int width = 1280;  ///< screen coordinates
  int height = 800;
  bool visible = true;
  bool vsync = true;
};

/// One window and its context. It initialises GLFW and terminates it when destroyed, so at most
/// one GlfwWindow exists at a time.
class GlfwWindow final : public GlContext {
 public:
  /// Opens the window and makes its context current; throws GlError with GLFW's reason (e.g. "no
  /// X display: ...; run under xvfb-run, or use `handrig render` to render without a window").
  explicit GlfwWindow(const WindowOptions& options = {});
  ~GlfwWindow() override;
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  void make_current() override;
  const GladGLContext& gl() const override;
  std::string description() const override;

  GLFWwindow* handle() const { return window_; }
  /// The framebuffer's size in pixels (may differ from the window's size on HiDPI screens).
  void framebuffer_size(int& width, int& height) const;
  void swap_buffers();
  bool should_close() const;

 private:
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<GladGLContext> gl_;  ///< behind a pointer so that this header needs no glad
};

}  // namespace handrig::render
