#pragma once
// `--pose POSE.json` and `--set JOINT.DOF=DEG ...`, shared by `handrig pose` and `handrig render`.
#include <string>
#include <vector>

#include "app/command_line.h"
#include "rig/posing.h"

namespace handrig::app {

/// The options pose_from_args reads (--pose, --set) followed by `others`: a command's options.
std::vector<OptionSpec> with_pose_options(std::vector<OptionSpec> others);

/// The pose the arguments ask for: the rig's stored pose, replaced by `--pose` if given, then each
/// `--set` on top. Angles are clamped to their limits; each clamped one is printed to stderr as a
/// warning. Throws UsageError for a malformed `--set`, InputError for an unknown joint or DOF.
ResolvedPose pose_from_args(const ParsedArgs& args, const Rig& rig, const std::string& usage);
/// The same before the lookup and clamping: the angles as asked for.
PoseAngles requested_pose(const ParsedArgs& args, const Rig& rig, const std::string& usage);

}  // namespace handrig::app
