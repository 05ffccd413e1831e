// handrig_bench: registers the benchmarks in report order and describes the scene in the context.
#include <tbb/info.h>

#include <string>

#include "bench/bench_scene.h"
#include "bench/benchmarks.h"

namespace handrig::bench {
namespace {

void register_all() {
  using benchmark::RegisterBenchmark;
  const auto ms = benchmark::kMillisecond;
  // Wall-clock time throughout: the Deformer runs its work in a TBB arena, even with one thread.
  RegisterBenchmark("freeze_cgal", freeze_cgal)->Unit(ms)->UseRealTime()->Iterations(1);
  RegisterBenchmark("freeze_handrig", [](benchmark::State& s) { freeze_handrig(s, 1); })->Unit(ms)->UseRealTime();
  RegisterBenchmark("sibson_handrig", sibson_handrig)->Unit(ms)->UseRealTime();
  RegisterBenchmark("freeze_handrig_threads", [](benchmark::State& s) { freeze_handrig(s, 0); })
      ->Unit(ms)
      ->UseRealTime();
  RegisterBenchmark("deform_lbs", deform_lbs)->Unit(ms)->UseRealTime();
  RegisterBenchmark("deform_d1", [](benchmark::State& s) { deform_dffd(s, 1); })->Unit(ms)->UseRealTime();
  RegisterBenchmark("deform_d3", [](benchmark::State& s) { deform_dffd(s, 3); })->Unit(ms)->UseRealTime();
  RegisterBenchmark("freeze_full", [](benchmark::State& s) { freeze_handrig(s, 0); })->Unit(ms)->UseRealTime();
  RegisterBenchmark("refreeze_local", refreeze_local)->Unit(ms)->UseRealTime();
}

}  // namespace
}  // namespace handrig::bench

int main(int argc, char** argv) {
  using namespace handrig::bench;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_all();
  const Scene& s = shared_scene();
  benchmark::AddCustomContext("scene", "finger capsule, " + std::to_string(s.mesh.vertex_count()) + " vertices, " +
                                           std::to_string(s.controls.size()) + " control points (" +
                                           std::to_string(s.constraint_count) + " constraint), " +
                                           std::to_string(s.bones.size()) + " bones");
  benchmark::AddCustomContext("tbb_threads", std::to_string(tbb::info::default_concurrency()));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
