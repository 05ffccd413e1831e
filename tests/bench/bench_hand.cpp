// The generated hand at the resolutions --hands selects (bench_main.cpp): a full freeze, the
// frame's deform at degrees 1 and 3 against linear blend skinning with 4 influences on the same
// mesh, a local re-freeze after inserting one point, and the vertex normals after a frame, all
// over the incremental path and recomputed in full. Counters: vertices, bytes_per_vertex (the
// Deformer's per-vertex state, Deformer::frozen_bytes), neighbours.
#include <chrono>
#include <map>
#include <memory>
#include <vector>

#include "bench/bench_scene.h"
#include "bench/benchmarks.h"
#include "bench/hand_scene.h"
#include "dffd/grouped_deformer.h"
#include "render/vertex_normals.h"
#include "rig/point_groups.h"

namespace handrig::bench {
namespace {

std::string rig_file_path;

// Resolution -1: the rig file of set_rig_file.
const HandScene& scene(int resolution) {
  return resolution < 0 ? rig_file_scene(rig_file_path) : hand_scene(resolution);
}

DffdOptions hand_options(const HandScene& s, int degree) {
  DffdOptions o = s.rig.dffd;
  o.degree = degree;
  o.threads = 0;
  return o;
}

const Deformer& hand_deformer(const HandScene& s, int degree) {
  static std::map<std::pair<int, int>, std::unique_ptr<Deformer>> frozen;
  auto& d = frozen[{s.resolution, degree}];
  if (!d) d = std::make_unique<Deformer>(s.mesh.positions, s.rig.control_points(), hand_options(s, degree));
  return *d;
}

// The grouped evaluator of hand_deformer(s, 3), its groups from the rig's point motions.
struct Grouped {
  PointMotions motions;
  PointGroups groups;
  std::unique_ptr<GroupedDeformer> deformer;
};
const Grouped& hand_grouped(const HandScene& s) {
  static std::map<int, std::unique_ptr<Grouped>> frozen;
  auto& g = frozen[s.resolution];
  if (!g) {
    g = std::make_unique<Grouped>();
    g->motions = assign_point_motions(s.rig);
    g->groups = group_points(g->motions);
    g->deformer = std::make_unique<GroupedDeformer>(hand_deformer(s, 3), g->groups.group_of_point,
                                                    static_cast<int>(g->groups.motion.size()));
  }
  return *g;
}

void counters(benchmark::State& state, const HandScene& s, std::size_t items) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * items));
  state.counters["vertices"] = static_cast<double>(s.mesh.vertex_count());
}

}  // namespace

void hand_freeze(benchmark::State& state, int resolution) {
  const HandScene& s = scene(resolution);
  std::unique_ptr<Deformer> d;
  for (auto _ : state) {
    state.PauseTiming();
    d.reset();
    state.ResumeTiming();
    d = std::make_unique<Deformer>(s.mesh.positions, s.rig.control_points(), hand_options(s, 3));
  }
  counters(state, s, s.mesh.vertex_count());
  state.counters["bytes_per_vertex"] = static_cast<double>(d->frozen_bytes()) / s.mesh.vertex_count();
  state.counters["neighbours"] = mean_neighbours(*d);
  state.counters["nodes"] = static_cast<double>(d->nodes().size());
}

void hand_deform_lbs(benchmark::State& state, int resolution) {
  const HandScene& s = scene(resolution);
  const LinearBlendSkin skin(s.mesh.positions, s.bones);
  std::vector<glm::dvec3> out(skin.vertex_count());
  for (auto _ : state) {
    skin.deform(s.bone_pose, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  counters(state, s, out.size());
  state.counters["influences"] = LinearBlendSkin::kInfluences;
}

void hand_deform_dffd(benchmark::State& state, int resolution, int degree) {
  const HandScene& s = scene(resolution);
  const Deformer& d = hand_deformer(s, degree);
  std::vector<glm::dvec3> out(d.vertex_count());
  for (auto _ : state) {
    d.deform(s.pose, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  counters(state, s, out.size());
  state.counters["bytes_per_vertex"] = static_cast<double>(d.frozen_bytes()) / s.mesh.vertex_count();
}

void set_rig_file(const std::string& path) { rig_file_path = path; }

void hand_deform_grouped(benchmark::State& state, int resolution) {
  const HandScene& s = scene(resolution);
  const Deformer& d = hand_deformer(s, 3);
  const Grouped& g = hand_grouped(s);
  const std::vector<GroupMotion> motions = group_motions(s.rig.skeleton, g.groups, s.angles);
  const std::vector<double> weights = pose_weights(s.rig, g.motions, s.angles);
  std::vector<glm::dvec3> out(d.vertex_count());
  for (auto _ : state) {
    g.deformer->deform(d, motions, weights, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  counters(state, s, out.size());
  const GroupedRowCounts& n = g.deformer->counts();
  state.counters["bytes_per_vertex"] = static_cast<double>(g.deformer->bytes()) / s.mesh.vertex_count();
  state.counters["groups"] = static_cast<double>(g.groups.motion.size());
  state.counters["groups_per_row"] = static_cast<double>(n.terms - n.weighted_terms + n.weighted_terms / 4) / std::max<std::size_t>(1, n.grouped + n.weighted);
  state.counters["weighted_rows"] = static_cast<double>(n.weighted);
  state.counters["generic_rows"] = static_cast<double>(n.generic);
}

// As refreeze_local on the finger: insert the probe timed, remove it untimed.
void hand_refreeze_local(benchmark::State& state, int resolution) {
  const HandScene& s = scene(resolution);
  Deformer d(s.mesh.positions, s.rig.control_points(), hand_options(s, 3));
  const int inserted = static_cast<int>(d.control_count());
  // The first local edit also builds the index of the mesh's vertices that every later edit
  // reuses: it is done before the timed loop, its wall time reported as `first_edit_ms`.
  const auto start = std::chrono::steady_clock::now();
  d.insert_control_point(s.probe);
  const std::chrono::duration<double, std::milli> first = std::chrono::steady_clock::now() - start;
  d.remove_control_point(inserted);
  EditStats insert;
  for (auto _ : state) {
    insert = d.insert_control_point(s.probe);
    state.PauseTiming();
    d.remove_control_point(inserted);
    state.ResumeTiming();
  }
  counters(state, s, insert.recomputed);
  state.counters["recomputed"] = static_cast<double>(insert.recomputed);
  state.counters["full"] = insert.full;
  state.counters["first_edit_ms"] = first.count();
}

// Normals of the skin with index_pip flexed after the rest frame (a joint drag): `incremental`
// through IncrementalNormals (only where the skin moved), else in full.
void hand_normals(benchmark::State& state, int resolution, bool incremental) {
  const HandScene& s = scene(resolution);
  const Deformer& d = hand_deformer(s, 3);
  const std::vector<glm::dvec3> rest = d.deform(s.rest_pose), posed = d.deform(s.one_joint);
  render::IncrementalNormals normals;
  std::size_t recomputed = 0;
  for (auto _ : state) {
    if (incremental) {
      state.PauseTiming();
      normals.update(rest, s.mesh.triangles);  // the frame before
      state.ResumeTiming();
      benchmark::DoNotOptimize(normals.update(posed, s.mesh.triangles).data());
      recomputed = normals.recomputed();
    } else {
      benchmark::DoNotOptimize(render::area_weighted_normals(posed, s.mesh.triangles).data());
      recomputed = posed.size();
    }
  }
  counters(state, s, posed.size());
  state.counters["recomputed"] = static_cast<double>(recomputed);
}

}  // namespace handrig::bench
