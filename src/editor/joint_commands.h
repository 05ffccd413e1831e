#pragma once
// Commands on the skeleton: add, remove, rename and re-parent joints, move a joint's rest centre,
// fit the skeleton to the wrinkles. Each is one undo step; an impossible edit (a joint cycle, a
// name taken, a joint a wrinkle still uses) throws InputError and changes nothing.
#include <memory>
#include <optional>
#include <string>

#include "editor/command.h"

namespace handrig::editor {

/// A new joint `name` under `parent` (a root when nullopt) with its rest centre at `center` (mesh
/// units). It copies its parent's DOFs (names, axes, limits) — fitting the skeleton to its wrinkle
/// sets the axis later; a root gets one DOF, `flex` about -x, limits -90..90. Selects it.
std::unique_ptr<Command> add_joint(std::string name, std::optional<std::string> parent, glm::dvec3 center);
/// Removes a joint no wrinkle uses; its children move up to its parent, its pose goes. Refused
/// for the last joint.
std::unique_ptr<Command> remove_joint(std::string name);
/// Renames a joint, in the wrinkles that use it and in the pose too.
std::unique_ptr<Command> rename_joint(std::string name, std::string new_name);
/// Gives a joint another parent (nullopt: it becomes a root); refused when `parent` is the joint
/// or below it.
std::unique_ptr<Command> set_joint_parent(std::string name, std::optional<std::string> parent);
/// Moves a joint's rest centre to `center` (mesh units). Consecutive moves of one joint in a drag
/// merge into one step.
std::unique_ptr<Command> move_joint_center(std::string name, glm::dvec3 center);
/// Fits the joints' centres and axes to the wrinkles (fit_skeleton_to_wrinkles).
std::unique_ptr<Command> fit_skeleton();

}  // namespace handrig::editor
