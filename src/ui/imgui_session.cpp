#include "ui/imgui_session.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <vector>

#include "render/gl_context.h"

namespace handrig::ui {
namespace {

// A key pressed and released between two frames (a quick tap at a low frame rate, e.g. Enter
// after typing into a field) reaches ImGui 1.86's KeysDown as nothing at all: its GLFW backend
// writes the state, not the events. The release of a key pressed since the frame began waits
// until ImGui has seen the key down for one frame.
GLFWkeyfun backend_key = nullptr;  // the backend's callback (which calls the window's own first)
std::vector<int> pressed_since_frame, released_early;

void on_key(GLFWwindow* window, int key, int scancode, int action, int mods) {
  if (backend_key) backend_key(window, key, scancode, action, mods);
  ImGuiIO& io = ImGui::GetIO();
  if (key < 0 || key >= IM_ARRAYSIZE(io.KeysDown)) return;
  if (action == GLFW_PRESS) {
    pressed_since_frame.push_back(key);
  } else if (action == GLFW_RELEASE && std::find(pressed_since_frame.begin(), pressed_since_frame.end(), key) != pressed_since_frame.end()) {
    io.KeysDown[key] = true;
    released_early.push_back(key);
  }
}

void apply_style(float scale) {
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 3;
  style.FrameRounding = 2;
  style.WindowBorderSize = 0;
  style.Colors[ImGuiCol_WindowBg].w = 0.9f;
  style.ScaleAllSizes(scale);
  ImFontConfig font;
  font.SizePixels = 13 * scale;
  ImGui::GetIO().Fonts->AddFontDefault(&font);
}

}  // namespace

ImGuiSession::ImGuiSession(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  float sx = 1, sy = 1;
  glfwGetWindowContentScale(window, &sx, &sy);
  apply_style(std::clamp(std::max(sx, sy), 1.0f, 4.0f));
  if (!ImGui_ImplGlfw_InitForOpenGL(window, true)) {
    ImGui::DestroyContext();
    throw render::GlError("Dear ImGui's GLFW backend did not start");
  }
  backend_key = glfwSetKeyCallback(window, on_key);  // the backend's shutdown puts the window's own back
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    throw render::GlError("Dear ImGui's OpenGL 3 backend did not start (it loads libGL.so.1)");
  }
}

ImGuiSession::~ImGuiSession() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiSession::new_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  for (const int key : released_early) ImGui::GetIO().KeysDown[key] = false;
  released_early.clear();
  pressed_since_frame.clear();
}

void ImGuiSession::render() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace handrig::ui
