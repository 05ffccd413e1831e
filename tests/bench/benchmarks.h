#pragma once
// The benchmark bodies, registered (with their units, iteration counts, timing modes) in
// bench_main.cpp in the order they are reported. All run on the shared scene (bench_scene.h).
#include <benchmark/benchmark.h>

#include <string>

namespace handrig::bench {

/// CGAL's sibson_natural_neighbor_coordinates_3 at every mesh vertex, in mesh order, one thread.
void freeze_cgal(benchmark::State& state);
/// A full Deformer construction (triangulate, Sibson rows, coefficients), degree 3, on
/// `threads` threads (0: all cores).
void freeze_handrig(benchmark::State& state, int threads);
/// Only handrig's Sibson queries at every mesh vertex, in mesh order, one thread.
void sibson_handrig(benchmark::State& state);
/// Inserting one standard control point into a frozen Deformer (local re-freeze), all cores.
void refreeze_local(benchmark::State& state);

/// Linear blend skinning of the mesh to the posed bones, 4 influences, all cores.
void deform_lbs(benchmark::State& state);
/// Deformer::deform of the posed frame at `degree`, all cores.
void deform_dffd(benchmark::State& state, int degree);

}  // namespace handrig::bench

namespace handrig::bench {

/// The generated hand at `resolution` (hand_scene.h): a full freeze (degree 3, all cores).
void hand_freeze(benchmark::State& state, int resolution);
/// Linear blend skinning of the hand to its posed bones, 4 influences, all cores.
void hand_deform_lbs(benchmark::State& state, int resolution);
/// Deformer::deform of the posed hand at `degree`, all cores.
void hand_deform_dffd(benchmark::State& state, int resolution, int degree);
/// GroupedDeformer::deform of the same posed hand (degree 3), its groups from the rig's point
/// motions, all cores.
void hand_deform_grouped(benchmark::State& state, int resolution);
/// The rig file the hand benchmarks of resolution -1 use (bench_main.cpp's --rig).
void set_rig_file(const std::string& path);
/// Inserting one standard point near the index finger (local re-freeze), all cores.
void hand_refreeze_local(benchmark::State& state, int resolution);
/// Vertex normals of the posed hand: over IncrementalNormals after the rest frame, or in full.
void hand_normals(benchmark::State& state, int resolution, bool incremental);

}  // namespace handrig::bench
