// Fuzz target: the pose file reader, against the finger rig's skeleton, and the pose it gives.
#include <cstddef>
#include <cstdint>

#include "dffd/error.h"
#include "fuzz_support.h"
#include "rig/pose_file.h"
#include "rig/posing.h"
#include "rig/rig_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace handrig;
  static const Rig rig = read_rig(fuzz::kData + "rigs/finger.rig.json");
  try {
    const PoseAngles pose = parse_pose(fuzz::text_of(data, size), "fuzz.pose.json", rig.skeleton);
    resolve_pose(rig.skeleton, pose, "pose");
  } catch (const InputError&) {
  }
  return 0;
}
