#pragma once
// The poses `handrig quality` measures: a 90-degree flex of each PIP, MCP and DIP (the thumb's MCP
// and IP) of one digit or of every digit in turn, the fist, and pose files.
#include <optional>
#include <string>
#include <vector>

#include "rig/rig.h"
#include "rig/skeleton.h"

namespace handrig::quality {

struct QualityPose {
  std::string kind;   ///< what is compared across digits: "PIP 90", "MCP 90", "DIP 90", "IP 90", "fist", a file's name
  std::string digit;  ///< the digit bent ("middle"), empty for the fist, pose files and a rig without digit names
  PoseAngles angles;
};

/// The digit a joint belongs to by its name: what comes before its last '_' ("middle_pip" ->
/// "middle"), empty for a name without one ("pip").
std::string digit_of(const std::string& joint);

/// One pose per joint of `skeleton` with a `flex` DOF whose name ends in mcp, pip, dip or ip
/// (after an '_', or the whole name), flexed by 90 degrees (posing clamps it to the limits); only
/// the digit `digit` when given. PIP, then MCP, then DIP and IP, digits in skeleton order. Throws
/// InputError (naming `what`) when `digit` names no digit of the skeleton.
std::vector<QualityPose> single_bends(const Skeleton& skeleton, const std::optional<std::string>& digit, const std::string& what);

}  // namespace handrig::quality
