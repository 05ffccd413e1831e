// handrig_bench: registers the benchmarks in report order and describes the scene in the context.
// Own flags (before Google Benchmark's): --hands=R[,R...] picks the generated hand's resolutions
// for the hand benchmarks (0: 26k vertices, the default; 2: 424k; 3: 1.7M; "none": skip them);
// --rig=FILE runs them also on a rig file and its mesh (as "rigfile/...");
// --hands_table prints their scaling table (markdown) after the run.
#include <tbb/info.h>

#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_scene.h"
#include "bench/benchmarks.h"
#include "bench/hand_table.h"

namespace handrig::bench {
namespace {

void register_all() {
  using benchmark::RegisterBenchmark;
  const auto ms = benchmark::kMillisecond;
  // Wall-clock time throughout: the Deformer runs its work in a TBB arena, even with one thread.
  // The deforms' and the hand's freezes' CPU column is the process's, all threads (on a shared
  // machine the wall time includes waiting for a core).
  RegisterBenchmark("freeze_cgal", freeze_cgal)->Unit(ms)->UseRealTime()->Iterations(1);
  RegisterBenchmark("freeze_handrig", [](benchmark::State& s) { freeze_handrig(s, 1); })->Unit(ms)->UseRealTime();
  RegisterBenchmark("sibson_handrig", sibson_handrig)->Unit(ms)->UseRealTime();
  RegisterBenchmark("freeze_handrig_threads", [](benchmark::State& s) { freeze_handrig(s, 0); })
      ->Unit(ms)
      ->UseRealTime();
  RegisterBenchmark("deform_lbs", deform_lbs)->Unit(ms)->UseRealTime()->MeasureProcessCPUTime();
  RegisterBenchmark("deform_d1", [](benchmark::State& s) { deform_dffd(s, 1); })->Unit(ms)->UseRealTime()->MeasureProcessCPUTime();
  RegisterBenchmark("deform_d3", [](benchmark::State& s) { deform_dffd(s, 3); })->Unit(ms)->UseRealTime()->MeasureProcessCPUTime();
  RegisterBenchmark("freeze_full", [](benchmark::State& s) { freeze_handrig(s, 0); })->Unit(ms)->UseRealTime();
  RegisterBenchmark("refreeze_local", refreeze_local)->Unit(ms)->UseRealTime();
}

// LBS and the two degrees side by side, so that their ratio comes from one stretch of the run.
void register_hand(int r) {
  using benchmark::RegisterBenchmark;
  const auto ms = benchmark::kMillisecond;
  const std::string p = r < 0 ? std::string("rigfile/") : "hand" + std::to_string(r) + "/";
  // One freeze at the large sizes: seconds each.
  auto* freeze = RegisterBenchmark((p + "freeze").c_str(), [r](benchmark::State& s) { hand_freeze(s, r); });
  freeze->Unit(ms)->UseRealTime()->MeasureProcessCPUTime();
  if (r >= 2) freeze->Iterations(1);
  RegisterBenchmark((p + "deform_lbs").c_str(), [r](benchmark::State& s) { hand_deform_lbs(s, r); })->Unit(ms)->UseRealTime()->MeasureProcessCPUTime();
  RegisterBenchmark((p + "deform_d1").c_str(), [r](benchmark::State& s) { hand_deform_dffd(s, r, 1); })->Unit(ms)->UseRealTime()->MeasureProcessCPUTime();
  RegisterBenchmark((p + "deform_d3").c_str(), [r](benchmark::State& s) { hand_deform_dffd(s, r, 3); })->Unit(ms)->UseRealTime()->MeasureProcessCPUTime();
  RegisterBenchmark((p + "deform_grouped").c_str(), [r](benchmark::State& s) { hand_deform_grouped(s, r); })
      ->Unit(ms)
      ->UseRealTime()
      ->MeasureProcessCPUTime();
  RegisterBenchmark((p + "deform_lbs_again").c_str(), [r](benchmark::State& s) { hand_deform_lbs(s, r); })
      ->Unit(ms)
      ->UseRealTime()
      ->MeasureProcessCPUTime();
  RegisterBenchmark((p + "refreeze_local").c_str(), [r](benchmark::State& s) { hand_refreeze_local(s, r); })
      ->Unit(ms)
      ->UseRealTime()
      ->MeasureProcessCPUTime();
  RegisterBenchmark((p + "normals_full").c_str(), [r](benchmark::State& s) { hand_normals(s, r, false); })
      ->Unit(ms)
      ->UseRealTime();
  RegisterBenchmark((p + "normals_incremental").c_str(), [r](benchmark::State& s) { hand_normals(s, r, true); })
      ->Unit(ms)
      ->UseRealTime();
}

// Takes --hands=... and --hands_table out of argv; returns the resolutions.
std::vector<int> hand_flags(int& argc, char** argv, bool& table) {
  std::vector<int> resolutions{0};
  bool rig_file = false;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.starts_with("--hands=")) {
      resolutions.clear();
      std::stringstream list(a.substr(8));
      for (std::string item; std::getline(list, item, ',');) {
        if (item == "none") continue;
        if (item.size() != 1 || item[0] < '0' || item[0] > '3')
          throw std::invalid_argument("--hands: resolutions are 0 to 3 (or none), got " + item);
        resolutions.push_back(item[0] - '0');
      }
    } else if (a.starts_with("--rig=")) {
      set_rig_file(a.substr(6));
      rig_file = true;
    } else if (a == "--hands_table") {
      table = true;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  if (rig_file) resolutions.push_back(-1);
  return resolutions;
}

}  // namespace
}  // namespace handrig::bench

int main(int argc, char** argv) {
  using namespace handrig::bench;
  bool table = false;
  std::vector<int> hands;
  try {
    hands = hand_flags(argc, argv, table);
  } catch (const std::exception& e) {
    std::cerr << "handrig_bench: " << e.what() << "\n";
    return 2;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_all();
  for (int r : hands) register_hand(r);
  const Scene& s = shared_scene();
  benchmark::AddCustomContext("scene", "finger capsule, " + std::to_string(s.mesh.vertex_count()) + " vertices, " +
                                           std::to_string(s.controls.size()) + " control points (" +
                                           std::to_string(s.constraint_count) + " constraint), " +
                                           std::to_string(s.bones.size()) + " bones");
  benchmark::AddCustomContext("tbb_threads", std::to_string(tbb::info::default_concurrency()));
  HandTableReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  if (table) reporter.write_table(std::cout);
  benchmark::Shutdown();
  return 0;
}
