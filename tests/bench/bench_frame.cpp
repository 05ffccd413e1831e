// Frame benchmarks: the bundled hand (assets/hand.rig.json) drawn offscreen (EGL surfaceless, Mesa
// llvmpipe) at 1024x768 as the editor window draws it, per layer, idle (nothing changed since the
// last frame) and while a joint is dragged (a new pose every frame); and the CPU parts of a frame.
// Each timed frame ends with glFinish, so the GPU's (here: the CPU rasteriser's) work is included.
#include <benchmark/benchmark.h>

#include <optional>
#include <string>

#include "dffd/box3.h"
#include "render/offscreen.h"
#include "render/overlay_instances.h"
#include "render/vertex_normals.h"
#include "rig/posing.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"
#include "ui/posed_rig.h"
#include "ui/rig_scene.h"
#include "view/camera.h"

namespace handrig::bench {
namespace {

constexpr int kWidth = 1024, kHeight = 768;

/// The hand, frozen once, with two poses a drag alternates between.
struct Hand {
  LoadedRig loaded;
  std::optional<RigDeformer> deformer;
  JointAngles rest, bent;
  ui::OverlaySizes sizes{};
  view::Camera camera;
};

const Hand& hand() {
  static const Hand h = [] {
    Hand h{load_rig(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.rig.json"), std::nullopt, {}, {}, {}, {}};
    h.deformer.emplace(h.loaded.rig, h.loaded.mesh.positions);
    h.rest = h.loaded.rig.skeleton.rest_angles();
    h.bent = resolve_pose(h.loaded.rig.skeleton, {{"index_pip", {{"flex", 40}}}, {"index_mcp", {{"flex", 20}}}}, "bench")
                 .angles;
    const Box3 box = view::bounds_of(h.loaded.mesh.positions);
    h.sizes = ui::OverlaySizes::for_diagonal(box.diagonal());
    h.camera = view::frame_box(box, view::NamedView::three_quarter, static_cast<double>(kWidth) / kHeight);
    return h;
  }();
  return h;
}

render::OffscreenRenderer& renderer() {
  static render::OffscreenRenderer r(render::Backend::egl);
  return r;
}

struct Layers {
  bool skin, controls, wrinkles, skeleton;
};

ui::RigLayers rig_layers(Layers l) {
  ui::RigLayers layers;
  layers.skin = l.skin;
  layers.controls = l.controls;
  layers.wrinkles = l.wrinkles;
  layers.skeleton = l.skeleton;
  return layers;
}

/// The frame of `posed` with the given versions (non-zero: the renderer uploads only on change).
ui::RigFrameView frame_of(const ui::PosedRig& posed, std::uint64_t positions_version) {
  ui::RigFrameView frame = posed.view();
  frame.topology_version = 1;
  frame.positions_version = positions_version;
  return frame;
}

void add_counters(benchmark::State& state, const render::Scene& scene) {
  state.counters["vertices"] = static_cast<double>(scene.skin.positions.size());
  state.counters["spheres"] = static_cast<double>(render::overlay_instances(scene).spheres.size());
  state.counters["samples"] = renderer().renderer().samples();
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

/// The same scene drawn again and again: what a redraw costs when nothing changed.
void frame_idle(benchmark::State& state, Layers l) {
  const Hand& h = hand();
  const ui::PosedRig posed = ui::pose_rig(*h.deformer, h.bent);
  render::Scene scene;
  ui::build_rig_scene(h.loaded.rig, h.loaded.mesh, frame_of(posed, 1), {}, rig_layers(l), h.sizes, scene);
  render::Renderer& r = renderer().renderer();
  r.draw(scene, h.camera, kWidth, kHeight);  // uploads the skin once
  r.finish();
  for (auto _ : state) {
    r.draw(scene, h.camera, kWidth, kHeight);
    r.finish();
  }
  add_counters(state, scene);
}

/// A joint dragged: every frame poses the rig anew (deform, control points, joints), rebuilds the
/// scene, uploads the skin and draws it.
void frame_drag(benchmark::State& state) {
  const Hand& h = hand();
  const ui::RigLayers layers = rig_layers({true, true, true, true});
  render::Renderer& r = renderer().renderer();
  render::Scene scene;
  ui::PosedRig posed;
  std::uint64_t version = 1000;
  for (auto _ : state) {
    const JointAngles& angles = version % 2 ? h.rest : h.bent;
    posed.skin.resize(h.loaded.mesh.positions.size());
    h.deformer->pose(angles, posed.skin);
    posed.controls = h.deformer->control_pose(angles);
    ui::posed_joint_centres(h.loaded.rig.skeleton, forward_kinematics(h.loaded.rig.skeleton, angles),
                            posed.joint_centres);
    ui::build_rig_scene(h.loaded.rig, h.loaded.mesh, frame_of(posed, ++version), {}, layers, h.sizes, scene);
    r.draw(scene, h.camera, kWidth, kHeight);
    r.finish();
  }
  add_counters(state, scene);
}

/// CPU only: the DFFD deform of the skin for one pose (all cores).
void frame_cpu_deform(benchmark::State& state) {
  const Hand& h = hand();
  std::vector<glm::dvec3> out(h.loaded.mesh.positions.size());
  for (auto _ : state) {
    h.deformer->pose(h.bent, out);
    benchmark::DoNotOptimize(out.data());
  }
}

/// CPU only: the skin's vertex normals from posed positions.
void frame_cpu_normals(benchmark::State& state) {
  const Hand& h = hand();
  const std::vector<glm::dvec3> posed = h.deformer->pose(h.bent);
  for (auto _ : state) benchmark::DoNotOptimize(render::area_weighted_normals(posed, h.loaded.mesh.triangles));
}

/// CPU only: refilling the scene from a posed frame, and flattening its overlays into instances.
void frame_cpu_scene(benchmark::State& state) {
  const Hand& h = hand();
  const ui::PosedRig posed = ui::pose_rig(*h.deformer, h.bent);
  const ui::RigLayers layers = rig_layers({true, true, true, true});
  render::Scene scene;
  std::uint64_t version = 1;
  for (auto _ : state) {
    ui::build_rig_scene(h.loaded.rig, h.loaded.mesh, frame_of(posed, ++version), {}, layers, h.sizes, scene);
    benchmark::DoNotOptimize(render::overlay_instances(scene));
  }
}

const bool registered = [] {
  using benchmark::RegisterBenchmark;
  const auto ms = benchmark::kMillisecond;
  const std::pair<const char*, Layers> idle[] = {{"frame_full_idle", {true, true, true, true}},
                                                     {"frame_skin_idle", {true, false, false, false}},
                                                     {"frame_controls_idle", {false, true, false, false}},
                                                     {"frame_empty_idle", {false, false, false, false}}};
  for (const auto& [name, layers] : idle)
    RegisterBenchmark(name, [layers](benchmark::State& s) { frame_idle(s, layers); })->Unit(ms)->MeasureProcessCPUTime()->UseRealTime();
  RegisterBenchmark("frame_full_drag", frame_drag)->Unit(ms)->MeasureProcessCPUTime()->UseRealTime();
  RegisterBenchmark("frame_cpu_deform", frame_cpu_deform)->Unit(ms)->UseRealTime();
  RegisterBenchmark("frame_cpu_normals", frame_cpu_normals)->Unit(ms)->UseRealTime();
  RegisterBenchmark("frame_cpu_scene", frame_cpu_scene)->Unit(ms)->UseRealTime();
  return true;
}();

}  // namespace
}  // namespace handrig::bench
