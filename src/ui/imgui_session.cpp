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

void on_key(GLFWwindow* window, int key, int scancode, int action, int mods) {
  ImGuiIO& io = ImGui::GetIO();
  auto& taps = *static_cast<ImGuiSession::KeyTaps*>(io.UserData);
  if (taps.backend_key) taps.backend_key(window, key, scancode, action, mods);
  if (key < 0 || key >= IM_ARRAYSIZE(io.KeysDown)) return;
  if (action == GLFW_PRESS) {
    taps.pressed_since_frame.push_back(key);
  } else if (action == GLFW_RELEASE &&
             std::find(taps.pressed_since_frame.begin(), taps.pressed_since_frame.end(), key) != taps.pressed_since_frame.end()) {
    io.KeysDown[key] = true;
    taps.released_early.push_back(key);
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
  ImGui::GetIO().UserData = &taps_;  // on_key's state, with the context it serves
  float sx = 1, sy = 1;
  glfwGetWindowContentScale(window, &sx, &sy);
  apply_style(std::clamp(std::max(sx, sy), 1.0f, 4.0f));
  if (!ImGui_ImplGlfw_InitForOpenGL(window, true)) {
    ImGui::DestroyContext();
    throw render::GlError("Dear ImGui's GLFW backend did not start");
  }
  taps_.backend_key = glfwSetKeyCallback(window, on_key);  // the backend's shutdown puts the window's own back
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
  for (const int key : taps_.released_early) ImGui::GetIO().KeysDown[key] = false;
  taps_.released_early.clear();
  taps_.pressed_since_frame.clear();
}

void ImGuiSession::render() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace handrig::ui
