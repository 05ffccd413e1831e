#pragma once
// Editing an animation (rig/animation.h) as the timeline does: keys set, moved and deleted per
// joint DOF or for all tracks at one time, the key times to draw, the file beside the rig.
// Times in seconds (>= 0), angles in degrees; keys at times closer than kKeyTimeTolerance are the
// same key. Refused edits throw InputError and leave the animation as it was.
#include <string>
#include <vector>

#include "rig/animation.h"
#include "rig/posing.h"

namespace handrig::editor {

inline constexpr double kKeyTimeTolerance = 1e-6;

/// Sets the key of `joint`.`dof` at `time` (replacing one there), the track made when missing;
/// tracks stay sorted by JOINT.DOF.
void set_key(Animation& animation, const std::string& joint, const std::string& dof, double time, double angle,
             Interpolation interpolation);
/// Keys every DOF of the joints `joints` (indices into `skeleton`; empty: every joint) at `time`
/// at their angles in `angles`. Returns the number of keys set.
int key_pose(Animation& animation, const Skeleton& skeleton, const JointAngles& angles, const std::vector<int>& joints, double time,
             Interpolation interpolation);
/// Deletes the keys at `time` of every track (a track left empty goes); returns how many went.
int delete_keys_at(Animation& animation, double time);
/// Moves the keys at `from` of every track to `to` (>= 0); refused when a track has another key
/// at `to` or the move would reorder a track's keys past a neighbour. Returns how many moved.
int move_keys_at(Animation& animation, double from, double to);
/// The distinct key times of all tracks, increasing.
std::vector<double> key_times(const Animation& animation);

/// Where the animation of the rig `rig_path` lives: NAME.anim.json beside NAME.rig.json (or
/// beside NAME.json); "" for a rig without a path.
std::string animation_path_for(const std::string& rig_path);

}  // namespace handrig::editor
