#pragma once
// The pose library (assets/poses/: rest, fist, point, pinch, tripod grip, spread, OK sign,
// relaxed, as handrig-pose files) and what the Pose panel does with poses: blend the current pose
// towards one, copy one digit's angles to another. Angles in degrees; results are rounded to the
// tenth of a degree the panel shows (shown_angle.h), so saved poses carry no float noise.
#include <string>
#include <vector>

#include "rig/posing.h"
#include "rig/rig.h"

namespace handrig::editor {

/// One pose of the library: its name (the file's name without `.pose.json`, e.g. "ok-sign") and path.
struct LibraryPose {
  std::string name;
  std::string path;
};

/// The `*.pose.json` files of `folder`, sorted by name; none for a folder that is not there.
std::vector<LibraryPose> library_poses(const std::string& folder);

/// Every DOF of the skeleton at `from + weight * (to - from)`, where `to` holds the DOFs `target`
/// names and 0 (rest) for the others; `weight` in [0, 1] (clamped). `from` is per joint index
/// (EditorState::angles()). Refused (InputError) for a joint or DOF of `target` the skeleton lacks.
PoseAngles blended_pose(const Skeleton& skeleton, const JointAngles& from, const PoseAngles& target, double weight);

/// The digit of a joint by its name: the part before the first '_' ("index_pip" -> "index"), or
/// "" for a name without one.
std::string digit_prefix(const std::string& joint);

/// The current pose with the joints of digit `to` (names `to`_X) set to the angles of the joints
/// `from`_X of the same suffix and DOF; DOFs either side lacks are left. Refused when the two
/// digits have no joint suffix in common.
PoseAngles copied_digit_pose(const Skeleton& skeleton, const JointAngles& angles, const std::string& from, const std::string& to);

/// The same as a mirror image: each DOF's angle times the sign that maps the source DOF's
/// rotation, reflected across the plane halfway between the two digits (its normal runs from the
/// first joint of `from` to that of `to`, rest centres), onto the target DOF's axis — flexion
/// keeps its sign, abduction (an axis in that plane) turns the other way, so index spread towards
/// the thumb becomes ring spread towards the little finger. Where the reflected axis is not
/// within 60 degrees of the target's either way the angle is copied as it is. Angles are clamped
/// to the target's limits. Refused as copied_digit_pose is.
PoseAngles mirrored_digit_pose(const Skeleton& skeleton, const JointAngles& angles, const std::string& from, const std::string& to);

/// The pose as a file would hold it: every DOF of every joint.
PoseAngles pose_of(const Skeleton& skeleton, const JointAngles& angles);

}  // namespace handrig::editor
