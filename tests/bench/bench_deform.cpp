// Per-frame deformation of the posed scene: linear blend skinning against DFFD at degrees 1 and 3.
#include <vector>

#include "bench/bench_scene.h"
#include "bench/benchmarks.h"
#include "bench/lbs.h"

namespace handrig::bench {

void deform_lbs(benchmark::State& state) {
  const Scene& s = shared_scene();
  static const LinearBlendSkin skin(s.mesh.positions, s.bones);
  std::vector<Mat34> transforms;
  for (const Affine& a : s.bone_pose) transforms.push_back(to_mat34(a));
  std::vector<glm::dvec3> out(skin.vertex_count());
  for (auto _ : state) {
    skin.deform(transforms, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * out.size()));
  state.counters["vertices"] = static_cast<double>(out.size());
  state.counters["influences"] = LinearBlendSkin::kInfluences;
}

// Every frame is the same posed frame with all Jacobians given: no estimation in the timed loop.
void deform_dffd(benchmark::State& state, int degree) {
  const Scene& s = shared_scene();
  const Deformer& d = shared_deformer(degree);
  std::vector<glm::dvec3> out(d.vertex_count());
  for (auto _ : state) {
    d.deform(s.pose, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * out.size()));
  state.counters["vertices"] = static_cast<double>(out.size());
  state.counters["neighbours"] = mean_neighbours(d);
}

}  // namespace handrig::bench
