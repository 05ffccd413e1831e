// Freezing: CGAL's Sibson coordinates against handrig's, full freezes, and one local re-freeze.
#include <memory>
#include <vector>

#include "bench/bench_scene.h"
#include "bench/benchmarks.h"
#include "dffd/delaunay.h"
#include "support/cgal_reference.h"

namespace handrig::bench {
namespace {

std::vector<glm::dvec3> scene_nodes() {
  const auto nodes = shared_deformer(3).nodes();
  return {nodes.begin(), nodes.end()};
}

// `neighbours`: mean natural neighbours over the vertices not at a node (as mean_neighbours).
void report(benchmark::State& state, std::size_t vertices, std::size_t nodes, double neighbours) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * vertices));
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["neighbours"] = neighbours;
}

}  // namespace

// The CGAL triangulation is built before the timed loop: only the queries are timed, which is
// what costs (triangulating ~1000 points takes about a millisecond).
void freeze_cgal(benchmark::State& state) {
  const Scene& s = shared_scene();
  const std::vector<glm::dvec3> nodes = scene_nodes();
  testing::CgalSibson cgal(nodes);
  std::vector<NeighborWeight> row;
  std::size_t entries = 0, found = 0, failed = 0;
  for (auto _ : state) {
    for (const glm::dvec3& x : s.mesh.positions) {
      if (!cgal.coordinates(x, row)) ++failed;
      else if (row.size() > 1) ++found, entries += row.size();
    }
  }
  report(state, s.mesh.vertex_count(), nodes.size(), found ? static_cast<double>(entries) / found : 0.0);
  state.counters["failed"] = static_cast<double>(failed / std::max<std::size_t>(1, state.iterations()));
}

void freeze_handrig(benchmark::State& state, int threads) {
  const Scene& s = shared_scene();
  std::unique_ptr<Deformer> d;
  for (auto _ : state) {
    state.PauseTiming();  // freeing the previous iteration's deformer is not part of a freeze
    d.reset();
    state.ResumeTiming();
    d = std::make_unique<Deformer>(s.mesh.positions, s.controls, bench_options(3, threads));
  }
  report(state, s.mesh.vertex_count(), d->nodes().size(), mean_neighbours(*d));
}

// Same queries as freeze_cgal (every vertex, constraint-bound ones included), triangulation untimed.
void sibson_handrig(benchmark::State& state) {
  const Scene& s = shared_scene();
  const std::vector<glm::dvec3> nodes = scene_nodes();
  const Delaunay dt(nodes, {});
  SibsonQuery query(dt.tets());
  std::vector<NeighborWeight> row;
  std::size_t entries = 0, found = 0;
  for (auto _ : state) {
    for (const glm::dvec3& x : s.mesh.positions) {
      if (query.compute(x, row) == SibsonStatus::Inside) ++found, entries += row.size();
    }
  }
  report(state, s.mesh.vertex_count(), nodes.size(), found ? static_cast<double>(entries) / found : 0.0);
  state.counters["fallback_fraction"] =
      static_cast<double>(query.fallback_count()) / static_cast<double>(state.iterations() * s.mesh.vertex_count());
}

// Times the insertion only: each iteration then removes the point again with the timer paused, so
// every insertion starts from the same frozen state. Items are the recomputed vertices.
void refreeze_local(benchmark::State& state) {
  const Scene& s = shared_scene();
  static Deformer d(s.mesh.positions, s.controls, bench_options(3, 0));
  const int inserted = static_cast<int>(d.control_count());
  EditStats insert, remove;
  for (auto _ : state) {
    insert = d.insert_control_point(s.probe);
    state.PauseTiming();
    remove = d.remove_control_point(inserted);
    state.ResumeTiming();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * insert.recomputed));
  state.counters["vertices"] = static_cast<double>(s.mesh.vertex_count());
  state.counters["recomputed"] = static_cast<double>(insert.recomputed);
  state.counters["recomputed_remove"] = static_cast<double>(remove.recomputed);
  state.counters["full"] = insert.full || remove.full;
}

}  // namespace handrig::bench
