#pragma once
// The rig's control points in rigid groups (grouped_deformer.h): points with the same motion
// (posing.h: equal role and joints) receive the same rigid transform in every pose, so a posed
// frame is one transform a group. Still points form one group (the identity).
#include <vector>

#include "dffd/grouped_deformer.h"
#include "rig/posing.h"

namespace handrig {

struct PointGroups {
  std::vector<int> group_of_point;  ///< by Rig::points index
  std::vector<PointMotion> motion;  ///< by group: the role and joints its points share
};

/// Groups `motions` (in Rig::points order) by (role, joints), in order of first appearance.
PointGroups group_points(const PointMotions& motions);

/// Each group's transform for `angles` (the points' Jacobian is its rotation), as
/// pose_control_points moves the group's points.
std::vector<GroupMotion> group_motions(const Skeleton& skeleton, const PointGroups& groups, const JointAngles& angles);

}  // namespace handrig
