#pragma once
// Pose -> control points (DESIGN.md §3). Each control point is moved by one joint: of the wrinkles
// that name it, the one whose joint is deepest; at one joint its wrinkle-line role wins over
// influenced. Wrinkle points turn by half the joint's angles on top of the parent's transform,
// influenced and inflation points by the full angles (T_j); a point shared by sibling wrinkles
// (the metacarpals) turns by the mean of their angles. Each point's Jacobian is the rotation it
// received; inflation weights follow their curves.
#include <string>
#include <vector>

#include "rig/rig.h"

namespace handrig {

/// How a pose moves one control point.
struct PointMotion {
  enum class Role { Still, Line, Full };
  Role role = Role::Still;  ///< Still: in no wrinkle; Line: half angles; Full: the whole T_j
  /// The joint that moves the point, or several sibling joints whose mean angles do.
  std::vector<int> joints;
  int inflation_wrinkle = -1;  ///< the wrinkle whose curve sets the point's weight, or -1
};

/// The motions of all of a rig's points (in Rig::points order) and the warnings found on the way:
/// a point claimed by joints in different chains, a point in no wrinkle beyond the root (on the side
/// of its children) and nearer to another joint than to the root.
struct PointMotions {
  std::vector<PointMotion> motions;
  std::vector<std::string> warnings;
};

/// Decides which joint moves each point. The rig must be valid (check_rig).
PointMotions assign_point_motions(const Rig& rig);

/// Pose angles clamped to the joints' limits.
struct ResolvedPose {
  JointAngles angles;
  /// One line per clamped angle, e.g. "index_pip.flex: 130 clamped to 110".
  std::vector<std::string> clamped;
};

/// Looks up `pose` in the skeleton and clamps each angle to its DOF's limits. Throws InputError
/// (prefixed by `what`, e.g. the pose file) for a joint or DOF the skeleton does not have.
ResolvedPose resolve_pose(const Skeleton& skeleton, const PoseAngles& pose, const std::string& what);

/// The transform that moves a point with motion `m` for `angles` (world transforms `world` from
/// forward_kinematics of the same angles).
Rigid point_transform(const Skeleton& skeleton, const PointMotion& m, const JointAngles& angles,
                      const std::vector<Rigid>& world);

/// The weights of the rig's control points for `angles` (inflation points follow their curves).
std::vector<double> pose_weights(const Rig& rig, const PointMotions& motions, const JointAngles& angles);

/// Deformed positions, Jacobians and weights of the rig's control points for `angles`.
ControlPose pose_control_points(const Rig& rig, const PointMotions& motions, const JointAngles& angles);

}  // namespace handrig
