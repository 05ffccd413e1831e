#pragma once
// Finding the parts of a rig an edit names, with the message the user reads when one is missing.
#include <string>
#include <vector>

#include "rig/rig.h"

namespace handrig::editor {

/// Index in rig.points of the point `id`; throws InputError "control point ID does not exist".
int point_index_of(const Rig& rig, int id);
/// Index in rig.wrinkles of the wrinkle `name`; throws InputError "no wrinkle is called NAME".
int wrinkle_index_of(const Rig& rig, const std::string& name);
/// Index in the skeleton of the joint `name`; throws InputError "no joint is called NAME".
int joint_index_of(const Skeleton& skeleton, const std::string& name);

/// Throws InputError when `ids` is empty ("select control points first: WHAT"), names a point
/// twice or a point that does not exist.
void check_point_ids(const Rig& rig, const std::vector<int>& ids, const std::string& what);

/// True when `list` holds `id`.
bool contains(const std::vector<int>& list, int id);
/// `list` without the ids in `remove`, order kept.
std::vector<int> without(const std::vector<int>& list, const std::vector<int>& remove);

/// The first wrinkle whose line holds point `id`, else the first whose influenced set, axis or
/// inflation point does; nullptr when the point is in no wrinkle.
const Wrinkle* wrinkle_of_point(const Rig& rig, int id);

/// "pip" or "pip.flex": the wrinkle's joint and DOF as a label for messages.
std::string wrinkle_label(const Wrinkle& wrinkle);
/// "%g" of a number, for messages.
std::string format_value(double value);

}  // namespace handrig::editor
