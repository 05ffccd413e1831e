#pragma once
// Commands on wrinkles (DESIGN.md §3): create one from selected points, add or remove points to
// its line or influenced set, set its axis, its inflation point and curve, open or close its
// line, delete it. Each is one undo step; an impossible edit throws InputError and changes nothing.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor/command.h"

namespace handrig::editor {

/// The two point lists of a wrinkle.
enum class WrinkleRole { line, influenced };

/// A new wrinkle `name` at joint `joint` (for DOF `dof`, or all of the joint's DOFs) whose line is
/// `line` in that order (at least 2 points), open. Its axis points are the two line points whose
/// direction runs furthest along the DOF's current axis (so fitting the skeleton keeps the sign
/// of the axis; `wrinkle axis` changes them). The line points leave the influenced sets of this
/// joint's and deeper joints' wrinkles, whose claim would override the line. Selects the wrinkle.
std::unique_ptr<Command> create_wrinkle(std::string name, std::string joint, std::optional<std::string> dof,
                                        std::vector<int> line);

/// Adds `ids` to the wrinkle's line (at its end, in order; they leave the influenced sets of this
/// joint's and deeper joints' wrinkles) or to its influenced set (they leave its line; refused for
/// one of its axis points).
std::unique_ptr<Command> add_to_wrinkle(std::string wrinkle, WrinkleRole role, std::vector<int> ids);
/// Takes `ids` out of the wrinkle's line (refused for an axis point; a closed line left with
/// fewer than 3 points opens) or influenced set. Refused when none of them is there.
std::unique_ptr<Command> remove_from_wrinkle(std::string wrinkle, WrinkleRole role, std::vector<int> ids);

/// The wrinkle's axis runs from line point `first` to line point `second` (replacing axis_from).
std::unique_ptr<Command> set_axis_points(std::string wrinkle, int first, int second);
/// The wrinkle takes its axis from wrinkle `source` (replacing its axis points); refused for a
/// cycle of axis_from links.
std::unique_ptr<Command> set_axis_from(std::string wrinkle, std::string source);

/// The wrinkle's inflation point becomes `id` (an inflation point no other wrinkle has), with the
/// curve [[0, 1], [90, 3]] if it had none; nullopt removes the point and its curve.
std::unique_ptr<Command> set_inflation_point(std::string wrinkle, std::optional<int> id);
/// The inflation curve: [angle, weight] knots, angles (degrees) increasing, weights > 0; the
/// wrinkle needs an inflation point.
std::unique_ptr<Command> set_inflation_curve(std::string wrinkle, InflationCurve curve);

/// Closes (at least 3 line points) or opens the wrinkle's line.
std::unique_ptr<Command> set_wrinkle_closed(std::string wrinkle, bool closed);

/// Moves line point `id` of the wrinkle to place `position` (0: first) of its line, the others
/// keeping their order: the line's order is the curve's. Refused for a point not on the line or a
/// place outside [0, line size).
std::unique_ptr<Command> move_in_wrinkle_line(std::string wrinkle, int id, int position);

/// Deletes the wrinkle (its points stay); refused while another wrinkle takes its axis from it.
std::unique_ptr<Command> delete_wrinkle(std::string wrinkle);

}  // namespace handrig::editor
