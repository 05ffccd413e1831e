#pragma once
// The pose file (DESIGN.md §4): `{"format": "handrig-pose", "version": "1.0",
// "pose": {"index_pip": {"flex": 90}, ...}}`, angles in degrees.
#include <string>

#include "rig/rig.h"

namespace handrig {

/// Reads a pose file and checks it against `skeleton`: every joint and DOF it names exists
/// (`pose.json: /pose/index_pip/bend: joint index_pip has no DOF "bend"`). Angles outside the
/// limits are not errors: posing clamps them and says so.
PoseAngles read_pose(const std::string& path, const Skeleton& skeleton);
PoseAngles parse_pose(const std::string& text, const std::string& name, const Skeleton& skeleton);

/// The pose as file text (deterministic).
std::string pose_text(const PoseAngles& pose);
/// Atomic save keeping `PATH.bak`.
void save_pose(const std::string& path, const PoseAngles& pose);

}  // namespace handrig
