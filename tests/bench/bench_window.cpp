// The editor's real window loop (ui::EditorWindow, GLFW + Dear ImGui, OpenGL through Mesa) at
// 1280x800 on the bundled hand (HANDRIG_BENCH_RIG=FILE: another rig, e.g. a scan's), under an X
// server (xvfb-run; HANDRIG_BENCH_SHOT=FILE.png keeps a screenshot of the window mid-drag): each iteration a joint is dragged
// through the Workspace as the Pose tool drags it (one pose edit: posing and the CPU DFFD deform),
// then one frame is drawn as the window draws it, its parts timed (ui::FrameBreakdown). The idle
// benchmark, a frame with nothing changed, is the baseline of the same run. Without DISPLAY both
// are skipped (ctest's bench_smoke runs without an X server).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "editor/pose_commands.h"
#include "ui/editor_window.h"
#include "ui/workspace.h"

namespace handrig::bench {
namespace {

constexpr int kWidth = 1280, kHeight = 800;

bool have_display() {
  const char* d = std::getenv("DISPLAY");
  return d && *d;
}

struct Sums {
  double deform = 0, scene = 0, normals = 0, upload = 0, draw = 0, present = 0, ui = 0, swap = 0, total = 0, drawn = 0, triangles = 0;
  int n = 0;
  void add(double deform_ms, const ui::FrameBreakdown& b) {
    deform += deform_ms, scene += b.scene, normals += b.normals, upload += b.upload, draw += b.draw;
    present += b.present, ui += b.ui, swap += b.swap, drawn += b.drawn_fraction;
    triangles += b.triangles_fraction;
    total += deform_ms + b.total;
    ++n;
  }
  void report(benchmark::State& state) const {
    if (n == 0) return;
    const auto mean = [&](double v) { return v / n; };
    state.counters["deform_ms"] = mean(deform);
    state.counters["scene_ms"] = mean(scene);
    state.counters["normals_ms"] = mean(normals);
    state.counters["upload_ms"] = mean(upload);
    state.counters["draw_ms"] = mean(draw);
    state.counters["present_ms"] = mean(present);
    state.counters["ui_ms"] = mean(ui);
    state.counters["swap_ms"] = mean(swap);
    state.counters["drawn_pct"] = 100 * mean(drawn);
    state.counters["tris_pct"] = 100 * mean(triangles);
    state.counters["frame_ms"] = mean(total);
    state.counters["fps"] = 1000.0 / mean(total);
  }
};

void window_loop(benchmark::State& state, bool drag) {
  if (!have_display()) {
    state.SkipWithError("no DISPLAY: run under xvfb-run -s '-screen 0 1280x1024x24'");
    return;
  }
  const char* other = std::getenv("HANDRIG_BENCH_RIG");
  const auto opening = std::chrono::steady_clock::now();
  ui::Workspace workspace =
      ui::Workspace::open(other && *other ? std::string(other) : std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.rig.json");
  const double open_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - opening).count();
  ui::EditorWindow window({.width = kWidth, .height = kHeight});
  workspace.editor().set_tool(editor::Tool::pose_joint);
  workspace.editor().select_joint("index_pip");
  // The first frame uploads the mesh (chunks, normals, the closed-surface test): part of opening.
  const double first_frame_s = window.timed_frame(workspace).total / 1000;
  for (int k = 0; k < 4; ++k) window.timed_frame(workspace);  // the next frames settle ImGui
  Sums sums;
  int step = 0;
  double moved = 0;  // the vertices each pose edit moved (EditorState::skin_change), summed
  for (auto _ : state) {
    double deform_ms = 0;
    if (drag) {
      // Back and forth between 0 and 90 degrees, 3 degrees a frame, as one drag (one undo step).
      const double angle = 3.0 * (step < 30 ? step : 60 - step);
      step = (step + 1) % 60;
      const auto start = std::chrono::steady_clock::now();
      workspace.drag(editor::set_joint_angle("index_pip", "flex", angle), ui::EditKind::pose);
      deform_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      moved += static_cast<double>(workspace.state().skin_change().vertices.size());
    }
    sums.add(deform_ms, window.timed_frame(workspace));
  }
  // HANDRIG_BENCH_SHOT=FILE.png: the window as the drag left it (the drag not ended), to look at.
  if (const char* shot = std::getenv("HANDRIG_BENCH_SHOT"); drag && shot && *shot) {
    workspace.request_screenshot(shot);
    window.timed_frame(workspace);
  }
  workspace.end_drag();
  sums.report(state);
  const auto vertices = static_cast<double>(workspace.state().mesh().positions.size());
  state.counters["vertices"] = vertices;
  if (drag && sums.n > 0) state.counters["moved_pct"] = 100 * moved / sums.n / vertices;
  state.counters["open_s"] = open_s;  // reading, checking and freezing the rig
  state.counters["first_frame_s"] = first_frame_s;
}

const bool registered = [] {
  benchmark::RegisterBenchmark("window_idle", [](benchmark::State& s) { window_loop(s, false); })
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
  benchmark::RegisterBenchmark("window_drag", [](benchmark::State& s) { window_loop(s, true); })
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
  return true;
}();

}  // namespace
}  // namespace handrig::bench
