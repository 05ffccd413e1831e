#include "ui/editor_window.h"

#include <imgui.h>
#include <imgui_internal.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <exception>

#include "render/glfw_window.h"
#include "render/renderer.h"
#include "ui/editor_scene.h"
#include "ui/glfw_input.h"
#include "ui/hotkeys.h"
#include "ui/imgui_session.h"
#include "ui/panels.h"
#include "ui/redraw_stamp.h"
#include "ui/viewport_controller.h"
#include "ui/viewport_overlay.h"
#include "ui/window_capture.h"

namespace handrig::ui {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kFramesAfterEvent = 3;  // ImGui settles hover and popups over a few frames
constexpr double kIdleWaitSeconds = 0.5;
constexpr int kDragDownscale = 2;  // per axis, while the camera moves

/// Runs `step`; an exception becomes the error modal. Returns false when one was thrown.
template <typename Step>
bool guarded(Workspace& workspace, Step&& step) {
  try {
    step();
    return true;
  } catch (const std::exception& e) {
    workspace.fail(e.what());
  } catch (...) {
    workspace.fail("internal error: unknown exception");
  }
  return false;
}

/// Runs `step`; an exception becomes a warning in the status line (keys and clicks: nothing to answer).
template <typename Step>
void noted(Workspace& workspace, Step&& step) {
  try {
    step();
  } catch (const std::exception& e) {
    workspace.warn(e.what());
  }
}

void draw_selection_box(const ViewportController& viewport) {
  const auto box = viewport.selection_box();
  if (!box) return;
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  const ImVec2 a{static_cast<float>(box->first.x) / scale.x, static_cast<float>(box->first.y) / scale.y};
  const ImVec2 b{static_cast<float>(box->second.x) / scale.x, static_cast<float>(box->second.y) / scale.y};
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  draw->AddRectFilled(a, b, IM_COL32(120, 170, 255, 40));
  draw->AddRect(a, b, IM_COL32(120, 170, 255, 220));
}

}  // namespace

struct EditorWindow::Parts {
  explicit Parts(const EditorWindowOptions& options)
      : window({.title = "handrig", .width = options.width, .height = options.height, .visible = true, .vsync = true}),
        input(window.handle()),
        imgui(window.handle()),
        renderer(window) {}

  render::GlfwWindow window;
  GlfwInput input;  // before imgui: ImGui's backend chains to its callbacks
  ImGuiSession imgui;
  render::Renderer renderer;
  EditorScene scene;
  ViewportController viewport;
  PanelScratch scratch;
  FrameStats stats;
  std::deque<Clock::time_point> recent_frames;
  Clock::time_point last_pass = Clock::now();
  std::string title;
};

EditorWindow::EditorWindow(const EditorWindowOptions& options) : parts_(std::make_unique<Parts>(options)) {}

EditorWindow::~EditorWindow() {
  if (parts_) parts_->window.make_current();
}

int EditorWindow::run(Workspace& workspace) {
  Parts& p = *parts_;
  int frames_left = kFramesAfterEvent;
  workspace.set_wake([] { glfwPostEmptyEvent(); });
  while (!workspace.quitting()) {
    const RedrawStamp before = redraw_stamp(workspace);
    if (frames_left > 0) glfwPollEvents();
    else glfwWaitEventsTimeout(kIdleWaitSeconds);
    if (p.window.should_close()) {
      glfwSetWindowShouldClose(p.window.handle(), GLFW_FALSE);
      guarded(workspace, [&] { workspace.request_quit(); });
      frames_left = kFramesAfterEvent;
    }
    if (p.input.had_events()) frames_left = kFramesAfterEvent;
    guarded(workspace, [&] { workspace.tick(); });
    // Playback in real time: the clock's seconds since the last pass move the cursor on.
    const Clock::time_point now = Clock::now();
    if (workspace.playing) {
      const double seconds = std::chrono::duration<double>(now - p.last_pass).count();
      if (!guarded(workspace, [&] { workspace.advance(seconds); })) workspace.playing = false;
      frames_left = kFramesAfterEvent;
    }
    p.last_pass = now;
    if (redraw_stamp(workspace) != before) frames_left = kFramesAfterEvent;
    if (frames_left > 0) {
      frame(workspace);
      --frames_left;
      if (redraw_stamp(workspace) != before) frames_left = std::max(frames_left, kFramesAfterEvent - 1);
    }
  }
  workspace.set_wake(nullptr);
  workspace.keep_user_settings();
  return 0;
}

FrameBreakdown EditorWindow::timed_frame(Workspace& workspace) {
  glfwPollEvents();
  FrameBreakdown breakdown;
  frame(workspace, &breakdown);
  return breakdown;
}

void EditorWindow::frame(Workspace& workspace, FrameBreakdown* breakdown) {
  Parts& p = *parts_;
  const Clock::time_point start = Clock::now();
  // Milliseconds since `from`, the GPU's work finished first when timing.
  const auto since = [&](Clock::time_point from) {
    if (breakdown) p.renderer.finish();
    return std::chrono::duration<double, std::milli>(Clock::now() - from).count();
  };
  int width = 0, height = 0;
  p.window.framebuffer_size(width, height);
  if (width <= 0 || height <= 0) return;  // minimised

  p.imgui.new_frame();
  const ImGuiIO& io = ImGui::GetIO();
  Actions actions;
  const float menu_height = main_menu(workspace, actions);
  const PanelLayout layout =
      layout_panels(io.DisplaySize.x, io.DisplaySize.y, menu_height, ImGui::GetFontSize() / 13, workspace.panel_sizes);
  workspace.free_fraction = layout.free_fraction;
  workspace.panel_column = layout.tools.height + layout.outliner.height;
  const editor::EditorState& state = workspace.state();
  p.scratch.pose_folder = workspace.pose_library;
  p.scratch.worst_motion = workspace.worst_motion;
  const bool drawn = guarded(workspace, [&] {
    tools_panel(state, layout.tools, actions);
    outliner_panel(state, layout.outliner, actions);
    properties_panel(state, layout.properties, p.scratch, actions);
    display_panel(workspace.display, state, layout.display, actions);
    const float timeline_height = ImGui::GetFrameHeightWithSpacing() * 4 + ImGui::GetStyle().WindowPadding.y * 2;
    if (workspace.timeline_shown)
      timeline_panel(workspace, {layout.outliner.x + layout.outliner.width, layout.status.y - timeline_height,
                               layout.properties.x - layout.outliner.x - layout.outliner.width, timeline_height},
                   p.scratch, actions);
    status_bar(workspace, p.stats, layout.status);
    const float view_x = layout.outliner.x + layout.outliner.width;
    const float view_bottom = layout.status.y - (workspace.timeline_shown ? timeline_height : 0);
    draw_legend(workspace, {view_x, menu_height, layout.properties.x - view_x, view_bottom - menu_height});
    dialogs_panel(workspace, p.scratch, actions);
    draw_selection_box(p.viewport);
  });
  if (!drawn) ImGui::ErrorCheckEndFrameRecover(nullptr);  // a panel threw midway: close what it opened

  const InputFrame input = p.input.take();
  guarded(workspace, [&] { workspace.set_viewport({width, height}); });
  guarded(workspace, [&] { actions.run(workspace); });
  // Keys and mouse events in the order they happened: a frame of a big mesh can hold a tool's key
  // and the click after it (or before it), and the click must meet the tool chosen by then.
  for (const InputEvent& event : input.events) {
    InputFrame one = input;
    one.events = {event};
    noted(workspace, [&] { apply_keys(one, io.WantTextInput, workspace); });
    if (!workspace.dialogs.modal() && !guarded(workspace, [&] { p.viewport.handle(one, io.WantCaptureMouse, workspace); }))
      p.viewport.cancel(workspace);
  }
  if (workspace.dialogs.modal()) p.viewport.cancel(workspace);
  guarded(workspace, [&] {
    draw_point_rings(workspace, p.viewport.moving());
    draw_joint_gizmo(workspace, p.viewport);
  });

  if (breakdown) breakdown->ui = since(start);
  guarded(workspace, [&] {
    Clock::time_point t = Clock::now();
    const render::Scene& scene = p.scene.build(workspace.state(), workspace.display);
    if (breakdown) breakdown->scene = since(t);
    // Hovering and panel work change nothing in the scene: the last 3D frame stands; a dragged
    // joint or point redraws only the pixels it changes (Renderer::draw_if_changed). While the
    // camera moves every pixel changes: a quarter of them (the CPU rasteriser's cost is per pixel),
    // scaled up by present(); the frame after is full size again (the size is in the key).
    const int scale = p.viewport.camera_moving() ? kDragDownscale : 1;
    p.renderer.set_timing(breakdown != nullptr);
    const bool drew = p.renderer.draw_if_changed(scene, workspace.state().view.camera, std::max(1, width / scale),
                                                 std::max(1, height / scale));
    if (breakdown && drew) {
      const render::DrawTimes& times = p.renderer.times();
      breakdown->normals = times.normals, breakdown->upload = times.upload, breakdown->draw = times.draw;
      breakdown->drawn_fraction = times.drawn_fraction;
      breakdown->triangles_fraction = times.triangles_fraction;
    }
    t = Clock::now();
    p.renderer.present(width, height);
    if (breakdown) breakdown->present = since(t);
  });
  const Clock::time_point ui_start = Clock::now();
  p.imgui.render();
  if (breakdown) breakdown->ui += since(ui_start);
  if (const auto path = workspace.take_screenshot_request()) {
    int now_width = 0, now_height = 0;
    p.window.framebuffer_size(now_width, now_height);
    if (now_width != width || now_height != height) workspace.request_screenshot(*path);  // resized meanwhile: next frame
    else
      guarded(workspace, [&] {
        render::write_png(capture_back_buffer(p.window.gl(), width, height), *path);
        workspace.note("screenshot: wrote " + *path);
      });
  }
  const Clock::time_point swap_start = Clock::now();
  p.window.swap_buffers();
  if (breakdown) breakdown->swap = since(swap_start);

  if (const std::string title = workspace.title(); title != p.title) {
    glfwSetWindowTitle(p.window.handle(), title.c_str());
    p.title = title;
  }
  const Clock::time_point end = Clock::now();
  p.stats.frame_ms = std::chrono::duration<double, std::milli>(end - start).count();
  if (breakdown) breakdown->total = p.stats.frame_ms;
  p.recent_frames.push_back(end);
  while (end - p.recent_frames.front() > std::chrono::seconds(1)) p.recent_frames.pop_front();
  p.stats.fps = static_cast<double>(p.recent_frames.size());
}

}  // namespace handrig::ui
