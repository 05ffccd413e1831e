// The Properties panel: the selected points, joint and wrinkle, one section each.
#include <imgui.h>

#include "ui/panel_widgets.h"
#include "ui/panels.h"

namespace handrig::ui {

void properties_panel(const editor::EditorState& state, const PanelRect& rect, PanelScratch& scratch, Actions& actions) {
  begin_side_panel("Properties", rect, PanelRole::properties, actions);
  ImGui::PushItemWidth(-90);
  if (ImGui::CollapsingHeader("Control points", ImGuiTreeNodeFlags_DefaultOpen)) point_properties(state, scratch, actions);
  if (ImGui::CollapsingHeader("Joint", ImGuiTreeNodeFlags_DefaultOpen)) joint_properties(state, actions);
  if (ImGui::CollapsingHeader("Wrinkle", ImGuiTreeNodeFlags_DefaultOpen)) wrinkle_properties(state, scratch, actions);
  if (ImGui::CollapsingHeader("Pose")) pose_section(state, scratch, actions);
  if (ImGui::CollapsingHeader("Morphology")) morphology_section(scratch, actions);
  ImGui::PopItemWidth();
  ImGui::End();
}

}  // namespace handrig::ui
