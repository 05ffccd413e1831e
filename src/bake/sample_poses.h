#pragma once
// The poses the bake fits to (issue 18): each DOF across its range, a joint's two DOFs together,
// neighbouring joints (parent and child, adjacent siblings) together at the corners of their
// ranges, the fist, the spread hand, and random poses; and random poses on their own for
// measuring on poses not fitted to.
#include <cstdint>
#include <vector>

#include "rig/skeleton.h"

namespace handrig {

/// Every DOF alone at its min, min/2, max/2 and max (zero values skipped); each joint's two DOFs
/// together on the grid of those values; for each joint and its parent, and for each pair of
/// adjacent siblings (in joint order), each pair of their DOFs at the four corners of their
/// limits; the fist (every first DOF at its max, and at half of it); the spread hand (every second DOF at its min, and at its max, alone and with the half fist); then
/// `random_count` random_poses(seed). The rest pose comes first.
std::vector<JointAngles> sample_poses(const Skeleton& skeleton, int random_count, std::uint32_t seed);

/// `count` poses with each angle uniform within its limits, reproducibly from `seed`.
std::vector<JointAngles> random_poses(const Skeleton& skeleton, int count, std::uint32_t seed);

}  // namespace handrig
