#pragma once
// Dear ImGui (1.86) in a GLFW window with its GLFW and OpenGL 3 backends: context, style and font
// scaled to the monitor's content scale, frames. No imgui.ini is written.
#include <vector>

struct GLFWwindow;

namespace handrig::ui {

class ImGuiSession {
 public:
  /// Needs `window`'s context current; install the window's own callbacks first (ImGui chains to
  /// them). Throws GlError when a backend fails to start.
  explicit ImGuiSession(GLFWwindow* window);
  ~ImGuiSession();
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;

  void new_frame();
  /// Ends the frame and draws it over whatever the default framebuffer holds.
  void render();

  /// A key pressed and released between two frames (a quick tap at a low frame rate, e.g. Enter
  /// after typing into a field) reaches ImGui 1.86's KeysDown as nothing at all: its GLFW backend
  /// writes the state, not the events. The release of a key pressed since the frame began waits
  /// until ImGui has seen the key down for one frame. ImGui's io.UserData points here.
  struct KeyTaps {
    void (*backend_key)(GLFWwindow*, int, int, int, int) = nullptr;  ///< the backend's key callback (it calls the window's own first)
    std::vector<int> pressed_since_frame, released_early;            ///< GLFW key codes
  };

 private:
  KeyTaps taps_;
};

}  // namespace handrig::ui
