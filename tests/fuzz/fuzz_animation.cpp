// Fuzz target: the animation file reader, against the finger rig's skeleton, and sampling the
// animation it gives before, across and after its keys.
#include <cstddef>
#include <cstdint>

#include "dffd/error.h"
#include "fuzz_support.h"
#include "rig/animation.h"
#include "rig/posing.h"
#include "rig/rig_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace handrig;
  static const Rig rig = read_rig(fuzz::kData + "rigs/finger.rig.json");
  try {
    const Animation animation = parse_animation(fuzz::text_of(data, size), "fuzz.anim.json", &rig.skeleton);
    const double duration = animation_duration(animation);
    for (const double t : {-1.0, 0.0, 0.5 * duration, duration, duration + 1.0})
      resolve_pose(rig.skeleton, sample_animation(animation, t), "animation");
    if (parse_animation(animation_text(animation), "fuzz.anim.json", &rig.skeleton) != animation) __builtin_trap();
  } catch (const InputError&) {
  }
  return 0;
}
