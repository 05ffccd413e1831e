#pragma once
// The default hand skeleton (DESIGN.md §3) as a Skeleton, from the procedural hand's joint places.
#include <vector>

#include "mesh/hand_generator.h"
#include "rig/skeleton.h"

namespace handrig {

/// The skeleton of `joints` (parents named, given before their children), in their order.
Skeleton hand_skeleton(const std::vector<HandJoint>& joints);

}  // namespace handrig
