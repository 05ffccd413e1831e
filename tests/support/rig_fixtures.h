#pragma once
// The hand-made one-finger rig in tests/data/rigs (make_finger_rig.py): a capsule of radius 1
// along +y (y in [-1, 9]), joints `mcp` (y = 2; flex about -x, abduct about +z) and `pip` (y = 5;
// flex about -x), a closed wrinkle of constraint points at each, influenced points over each
// moved segment, an inflation point under the distal segment (-z) with curve [[0, 1], [90, 4]].
#include <string>

namespace handrig::testing {

inline const std::string kRigData = std::string(HANDRIG_SOURCE_DIR) + "/tests/data/rigs/";
inline const std::string kFingerRig = kRigData + "finger.rig.json";

}  // namespace handrig::testing
