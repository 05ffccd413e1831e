#pragma once
// Commands on the pose the editor shows (the rig's stored pose): posing only deforms, it never
// re-freezes. Each is one undo step.
#include <memory>
#include <string>

#include "editor/command.h"
#include "rig/rig.h"

namespace handrig::editor {

/// Sets DOF `dof` of joint `joint` to `degrees`, clamped to its limits (the note says so).
/// Consecutive angle changes of one joint in a drag merge into one step.
std::unique_ptr<Command> set_joint_angle(std::string joint, std::string dof, double degrees);
/// Replaces the whole pose by `pose` (a pose file's angles, joint -> DOF -> degrees), as the step
/// `name`. Refused for a joint or DOF the skeleton does not have or an angle that is not finite;
/// angles beyond a limit are clamped when posing (the note says how many). A non-empty
/// `merge_key` lets consecutive ones in a drag (scrubbing, playback) merge into one step.
std::unique_ptr<Command> set_pose(PoseAngles pose, std::string name = "load pose", std::string merge_key = {});
/// Back to the rest pose: every angle 0 (the rig stores no pose).
std::unique_ptr<Command> rest_pose();

}  // namespace handrig::editor
