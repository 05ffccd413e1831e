// Fuzz target: the rig reader, as `validate` runs it (the file, its mesh, the motions), and then
// what `pose` does with a rig that passed: it must not fail (nothing valid to validate fails later).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>

#include "dffd/error.h"
#include "dffd/finite.h"
#include "fuzz_support.h"
#include "rig/posing.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace handrig;
  LoadedRig loaded;
  try {
    loaded = load_rig(fuzz::input_file("fuzz.rig.json", data, size));
    assign_point_motions(loaded.rig);
  } catch (const InputError&) {
    return 0;
  }
  if (loaded.rig.points.size() > 2000 || loaded.mesh.vertex_count() > 20000) return 0;  // keep each run short
  try {
    const RigDeformer deformer(loaded.rig, loaded.mesh.positions, 1);
    const ResolvedPose pose = resolve_pose(loaded.rig.skeleton, loaded.rig.pose.value_or(PoseAngles{}), "pose");
    for (const glm::dvec3& x : deformer.pose(pose.angles))
      if (!is_finite(x)) std::abort();
  } catch (const InputError& e) {
    std::fprintf(stderr, "a rig that validates fails in pose: %s\n", e.what());
    std::abort();
  }
  return 0;
}
