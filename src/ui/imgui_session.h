#pragma once
// Dear ImGui (1.86) in a GLFW window with its GLFW and OpenGL 3 backends: context, style and font
// scaled to the monitor's content scale, frames. No imgui.ini is written.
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
};

}  // namespace handrig::ui
