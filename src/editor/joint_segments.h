#pragma once
// Which joint's segment of the hand holds a point at rest: the joint whose bone (from its centre
// to a child's centre; for a joint without children, the half-line beyond its centre, away from
// its parent) passes nearest. A point behind a root joint (on the far side of its centre from the
// bone nearest to it: the forearm, the finger's base) belongs to no joint: posing never moves it.
#include <optional>

#include "rig/skeleton.h"

namespace handrig::editor {

/// The joint (index in `skeleton`) whose segment holds the rest point `p` (mesh units), or nullopt
/// when no joint moves that part. Ties go to the deeper joint. A skeleton of one joint without a
/// parent or children holds everything.
std::optional<int> segment_joint(const Skeleton& skeleton, const glm::dvec3& p);

}  // namespace handrig::editor
