// Properties of the selected joint: a slider per DOF within its limits (a drag is one undo
// step), the rest pose, fitting the skeleton to the wrinkles.
#include <imgui.h>

#include "editor/joint_commands.h"
#include "editor/pose_commands.h"
#include "editor/shown_angle.h"
#include "ui/panel_widgets.h"
#include "ui/panels.h"

namespace handrig::ui {

void joint_properties(const editor::EditorState& state, Actions& actions) {
  const Skeleton& skeleton = state.rig().skeleton;
  const std::optional<int> j = state.selection.joint ? skeleton.find(*state.selection.joint) : std::nullopt;
  if (!j) {
    hint("none selected (click one in the Outliner, or with Select / Pose)");
  } else {
    const Joint& joint = skeleton.joint(*j);
    ImGui::Text("%s", joint.name.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("parent %s", joint.parent < 0 ? "none" : skeleton.joint(joint.parent).name.c_str());
    for (std::size_t d = 0; d < joint.dofs.size(); ++d) {
      const Dof& dof = joint.dofs[d];
      float angle = static_cast<float>(state.angles()[*j][d]);
      if (ImGui::SliderFloat(dof.name.c_str(), &angle, static_cast<float>(dof.min), static_cast<float>(dof.max), "%.1f deg"))
        actions.add([name = joint.name, dof = dof.name, angle](Workspace& w) {
          w.drag(editor::set_joint_angle(name, dof, editor::shown_angle(angle)), EditKind::pose);
        });
      if (ImGui::IsItemDeactivated()) actions.add([](Workspace& w) { w.end_drag(); });
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("axis (%.2f, %.2f, %.2f), limits %.0f to %.0f degrees", dof.axis.x, dof.axis.y, dof.axis.z, dof.min, dof.max);
    }
  }
  if (ImGui::Button("Rest pose")) actions.add([](Workspace& w) { w.edit(editor::rest_pose(), EditKind::pose); });
  same_line_if_fits("Fit skeleton to wrinkles");
  if (ImGui::Button("Fit skeleton to wrinkles")) actions.add([](Workspace& w) { w.edit(editor::fit_skeleton(), EditKind::rest); });
}

}  // namespace handrig::ui
