// Fuzz target: the skeleton file reader, and the auto-rig's check of a skeleton against a mesh
// (the finger's) before it builds anything.
#include <cstddef>
#include <cstdint>

#include "dffd/error.h"
#include "fuzz_support.h"
#include "mesh/mesh_io.h"
#include "rig/autorig.h"
#include "rig/skeleton_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace handrig;
  static const Mesh mesh = read_mesh(fuzz::kData + "rigs/finger.obj");
  try {
    const Skeleton skeleton = parse_skeleton(fuzz::text_of(data, size), "fuzz.skeleton.json");
    check_skeleton_for_autorig(mesh, skeleton);
  } catch (const InputError&) {
  }
  return 0;
}
