#include "ui/glfw_input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <utility>

namespace handrig::ui {
namespace {

Modifiers from_glfw(int mods) {
  return {.shift = (mods & GLFW_MOD_SHIFT) != 0, .ctrl = (mods & GLFW_MOD_CONTROL) != 0, .alt = (mods & GLFW_MOD_ALT) != 0};
}

}  // namespace

GlfwInput::GlfwInput(GLFWwindow* window) : window_(window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetKeyCallback(window, on_key);
  glfwSetMouseButtonCallback(window, on_button);
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetWindowRefreshCallback(window, on_refresh);
  glfwSetFramebufferSizeCallback(window, on_resize);
  double x = 0, y = 0;
  glfwGetCursorPos(window, &x, &y);
  frame_.cursor = to_pixels(x, y);
}

GlfwInput::~GlfwInput() {
  glfwSetKeyCallback(window_, nullptr);
  glfwSetMouseButtonCallback(window_, nullptr);
  glfwSetCursorPosCallback(window_, nullptr);
  glfwSetScrollCallback(window_, nullptr);
  glfwSetWindowRefreshCallback(window_, nullptr);
  glfwSetFramebufferSizeCallback(window_, nullptr);
  glfwSetWindowUserPointer(window_, nullptr);
}

GlfwInput& GlfwInput::of(GLFWwindow* window) { return *static_cast<GlfwInput*>(glfwGetWindowUserPointer(window)); }

InputFrame GlfwInput::take() {
  InputFrame frame = std::exchange(frame_, InputFrame{});
  frame_.cursor = frame.cursor;
  frame.modifiers = frame_.modifiers = modifiers_now();
  had_events_ = false;
  return frame;
}

view::Pixel GlfwInput::to_pixels(double x, double y) const {
  int w = 0, h = 0, fw = 0, fh = 0;
  glfwGetWindowSize(window_, &w, &h);
  glfwGetFramebufferSize(window_, &fw, &fh);
  const double sx = w > 0 ? static_cast<double>(fw) / w : 1, sy = h > 0 ? static_cast<double>(fh) / h : 1;
  return {x * sx, y * sy};
}

Modifiers GlfwInput::modifiers_now() const {
  const auto down = [&](int a, int b) { return glfwGetKey(window_, a) == GLFW_PRESS || glfwGetKey(window_, b) == GLFW_PRESS; };
  return {.shift = down(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT),
          .ctrl = down(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL),
          .alt = down(GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT)};
}

void GlfwInput::push(InputEvent event) {
  event.position = frame_.cursor;
  frame_.events.push_back(event);
  had_events_ = true;
}

void GlfwInput::on_key(GLFWwindow* window, int key, int, int action, int mods) {
  GlfwInput& input = of(window);
  input.had_events_ = true;
  if (action == GLFW_RELEASE) return;
  input.push({.type = InputEvent::Type::key, .key = key, .modifiers = from_glfw(mods)});
}

void GlfwInput::on_button(GLFWwindow* window, int button, int action, int mods) {
  MouseButton which;
  if (button == GLFW_MOUSE_BUTTON_LEFT) which = MouseButton::left;
  else if (button == GLFW_MOUSE_BUTTON_RIGHT) which = MouseButton::right;
  else if (button == GLFW_MOUSE_BUTTON_MIDDLE) which = MouseButton::middle;
  else return;
  of(window).push({.type = action == GLFW_PRESS ? InputEvent::Type::press : InputEvent::Type::release,
                   .button = which,
                   .modifiers = from_glfw(mods)});
}

void GlfwInput::on_cursor(GLFWwindow* window, double x, double y) {
  GlfwInput& input = of(window);
  input.frame_.cursor = input.to_pixels(x, y);
  input.push({.type = InputEvent::Type::move});
}

void GlfwInput::on_scroll(GLFWwindow* window, double, double dy) {
  of(window).push({.type = InputEvent::Type::scroll, .scroll = dy});
}

void GlfwInput::on_refresh(GLFWwindow* window) { of(window).had_events_ = true; }
void GlfwInput::on_resize(GLFWwindow* window, int, int) { of(window).had_events_ = true; }

}  // namespace handrig::ui
