#include "editor/pose_commands.h"

#include <algorithm>
#include <cmath>

#include "dffd/error.h"
#include "dffd/number_limits.h"
#include "editor/rig_edit_command.h"
#include "editor/rig_lookup.h"
#include "rig/posing.h"

namespace handrig::editor {

std::unique_ptr<Command> set_joint_angle(std::string joint, std::string dof, double degrees) {
  return rig_edit("pose " + joint, [=](const EditorState& state) {
    const Rig& rig = state.rig();
    const int j = joint_index_of(rig.skeleton, joint);
    const std::optional<int> d = rig.skeleton.find_dof(j, dof);
    if (!d) throw InputError("joint " + joint + " has no DOF \"" + dof + "\"");
    require_magnitude(degrees, joint + "." + dof + ": the angle");
    const Dof& limits = rig.skeleton.joint(j).dofs[*d];
    const double clamped = std::clamp(degrees, limits.min, limits.max);
    RigEdit edit{rig, state.selection, {}};
    const bool stored = rig.pose && rig.pose->count(joint) && rig.pose->at(joint).count(dof);
    if (clamped == state.angles()[j][*d] && !stored) return edit;  // already at that angle: nothing to store
    if (!edit.rig.pose) edit.rig.pose.emplace();
    (*edit.rig.pose)[joint][dof] = clamped;
    if (clamped != degrees)
      edit.note = joint + "." + dof + ": " + format_value(degrees) + " clamped to " + format_value(clamped) + " (its limit)";
    return edit;
  }, "pose joint " + joint);
}

std::unique_ptr<Command> set_pose(PoseAngles pose, std::string name, std::string merge_key) {
  return rig_edit(std::move(name), [pose = std::move(pose)](const EditorState& state) {
    const ResolvedPose resolved = resolve_pose(state.rig().skeleton, pose, "pose");  // checks joints and DOFs
    RigEdit edit{state.rig(), state.selection, {}};
    edit.rig.pose = pose;
    if (!resolved.clamped.empty()) edit.note = std::to_string(resolved.clamped.size()) + " angles clamped to their limits";
    return edit;
  }, std::move(merge_key));
}

std::unique_ptr<Command> rest_pose() {
  return rig_edit("rest pose", [](const EditorState& state) {
    RigEdit edit{state.rig(), state.selection, {}};
    edit.rig.pose.reset();
    return edit;
  });
}

}  // namespace handrig::editor
