#pragma once
// Collects a GLFW window's input events, in order, into InputFrames. Its callbacks are installed
// before ImGui's backend, which chains to them, so both see every event: a key pressed and
// released within one frame (as xdotool sends them) still counts as pressed here.
#include "ui/input_frame.h"

struct GLFWwindow;

namespace handrig::ui {

class GlfwInput {
 public:
  /// Installs the callbacks on `window` (and takes its user pointer); one GlfwInput per window.
  explicit GlfwInput(GLFWwindow* window);
  ~GlfwInput();
  GlfwInput(const GlfwInput&) = delete;
  GlfwInput& operator=(const GlfwInput&) = delete;

  /// The events since the last call.
  InputFrame take();
  /// Something happened since the last call (input, a resize, a redraw request).
  bool had_events() const { return had_events_; }

 private:
  static void on_key(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void on_button(GLFWwindow* window, int button, int action, int mods);
  static void on_cursor(GLFWwindow* window, double x, double y);
  static void on_scroll(GLFWwindow* window, double dx, double dy);
  static void on_refresh(GLFWwindow* window);
  static void on_resize(GLFWwindow* window, int width, int height);
  static GlfwInput& of(GLFWwindow* window);

  void push(InputEvent event);
  view::Pixel to_pixels(double x, double y) const;
  Modifiers modifiers_now() const;

  GLFWwindow* window_;
  InputFrame frame_;
  bool had_events_ = true;
};

}  // namespace handrig::ui
