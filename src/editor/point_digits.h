#pragma once
// Which digit of the hand a control point belongs to, so that a selection spanning two fingers
// can say so. A joint's digit is its ancestor just below the skeleton's root (the root's own
// child chain: thumb_cmc, index_mcp, ...); the root itself and what no joint holds are the palm
// (no digit). A point's digit is the digit of the joint whose segment holds its rest position
// (joint_segments.h).
#include <optional>
#include <string>
#include <vector>

#include "rig/rig.h"

namespace handrig::editor {

/// The digit of joint `j` (index in `skeleton`): the index of its ancestor whose parent is a
/// root, or nullopt for a root itself.
std::optional<int> joint_digit(const Skeleton& skeleton, int j);

/// The digit of the rig's point `id` (throws InputError for an unknown id).
std::optional<int> point_digit(const Rig& rig, int id);

/// The names of the digits (their first joints' names, e.g. "index_mcp") that the points `ids`
/// fall on, in skeleton order, without repeats; points of no digit add nothing.
std::vector<std::string> digits_of_points(const Rig& rig, const std::vector<int>& ids);

/// The points of `ids` whose digit is `digit` (nullopt: the palm), in their order.
std::vector<int> points_of_digit(const Rig& rig, const std::vector<int>& ids, std::optional<int> digit);

}  // namespace handrig::editor
