#pragma once
// Where the bundled rig (assets/hand.rig.json) is, for `handrig` and `handrig script` run without
// a rig.
#include <optional>
#include <string>

namespace handrig::app {

/// The first of: $HANDRIG_ASSETS/hand.rig.json; assets/ beside the executable or one folder up (a
/// build folder inside the source tree); share/handrig/assets/ of an install prefix; the source
/// tree's assets/ as configured at build time (a build folder anywhere). nullopt when none exists.
std::optional<std::string> bundled_rig();

}  // namespace handrig::app
