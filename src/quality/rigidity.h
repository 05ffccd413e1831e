#pragma once
// Rigidity: the segments a pose carries without bending them (the bones beyond the next joint from
// a bent one, e.g. the fingertip at an MCP bend) should move as rigid bodies; how far their skin,
// away from their joints, ends up off that rigid motion.
#include <span>
#include <vector>

#include "rig/bone_layout.h"
#include "rig/rigid.h"
#include "rig/skeleton.h"

namespace handrig::quality {

/// True when `angles` turns joint j (any DOF non-zero).
bool bent(const JointAngles& angles, int j);

/// The joints whose bones `angles` carries without bending: j unbent with a bent ancestor (the
/// bones beyond the next joint from a bent one: at an MCP bend the PIP's and the DIP's). In
/// skeleton order.
std::vector<int> carried_segments(const Skeleton& skeleton, const JointAngles& angles);

/// The worst vertex of a carried segment off its rigid motion.
struct RigidityError {
  double distance = 0;  ///< mesh units
  int vertex = -1;      ///< -1: no vertex measured
  int joint = -1;       ///< its segment
  int measured = 0;     ///< how many vertices were measured
};

/// Over the vertices owned by a joint of `carried` (bones.owner) lying more than half its bone's
/// length beyond the joint (along_bone > 0.5): the largest |posed - world[j](rest)|.
RigidityError rigidity_error(std::span<const glm::dvec3> rest, std::span<const glm::dvec3> posed, const BoneLayout& bones,
                             const std::vector<int>& carried, const std::vector<Rigid>& world);

}  // namespace handrig::quality
