// The GLFW window context: with an X server (ctest runs this under xvfb-run) the renderer draws
// into it and presents; without one, opening it says what to do.
#include <gtest/gtest.h>

#include <glad/gl.h>

#include <cstdlib>

#include "render/glfw_window.h"
#include "render/renderer.h"
#include "render_support.h"

namespace handrig::render::testing {
namespace {

bool have_display() {
  const char* d = std::getenv("DISPLAY");
  return d && *d;
}

TEST(GlfwWindow, RendersAndPresentsTheSameFrameItCaptures) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs this test again under xvfb-run)";
  GlfwWindow window({.title = "handrig test", .width = 160, .height = 120, .visible = false, .vsync = false});
  EXPECT_EQ(window.description().rfind("GLFW window: ", 0), 0u);
  int w = 0, h = 0;
  window.framebuffer_size(w, h);
  ASSERT_GT(w, 0);
  Renderer renderer(window);
  Scene scene;
  scene.spheres.push_back({{0, 0, 0}, 2, SphereKind::inflation});
  view::Camera cam;
  cam.distance = 15;
  renderer.draw(scene, cam, w, h);
  const Image frame = renderer.capture();
  renderer.present(w, h);
  // Read the window's back buffer: it holds the presented frame (bottom-up rows).
  const GladGLContext& gl = window.gl();
  std::vector<std::uint8_t> back(static_cast<std::size_t>(w) * h * 4);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.ReadBuffer(GL_BACK);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  const auto centre = frame.at(w / 2, h / 2);
  const std::size_t i = (static_cast<std::size_t>(h - 1 - h / 2) * w + w / 2) * 4;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[i + k], centre[k], 2);
  EXPECT_LT(chroma_distance(color_at(frame, w / 2, h / 2), palette::inflation_point), 0.12);
  window.swap_buffers();
}

TEST(GlfwWindow, WithoutAnXServerSaysWhatToDo) {
  if (have_display()) GTEST_SKIP() << "a DISPLAY is set";
  try {
    GlfwWindow window({.visible = false});
    ADD_FAILURE() << "a window opened without a display";
  } catch (const GlError& e) {
    EXPECT_NE(std::string(e.what()).find("no X display"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("xvfb-run"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace handrig::render::testing
