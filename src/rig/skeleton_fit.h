#pragma once
// The paper's implicit skeleton: joint centres and axes taken from the wrinkles.
#include "rig/rig.h"

namespace handrig {

/// The rig's skeleton fitted to its wrinkles. For a wrinkle with `axis_points` (a, b), its joint's
/// centre becomes the midpoint of a and b and its DOF's axis (the wrinkle's `dof`, or the first)
/// the direction a -> b, flipped if needed to keep the sign of the previous axis (so positive flex
/// still curls towards the palm). For a wrinkle with `axis_from`, the axis is the source wrinkle's
/// and the centre the previous centre projected onto the source's axis line (the same rotation,
/// kept near the anatomical place). A second DOF is re-orthogonalised against the new first axis.
/// Joints without wrinkles keep their place. The tree, names and limits never change.
Skeleton fit_skeleton_to_wrinkles(const Rig& rig);

}  // namespace handrig
