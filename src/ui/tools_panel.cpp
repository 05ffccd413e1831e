// The toolbar: one button per tool (the active one highlighted), Delete, Auto-rig.
#include <imgui.h>

#include "editor/point_commands.h"
#include "ui/panel_widgets.h"
#include "ui/panels.h"

namespace handrig::ui {
namespace {

struct ToolButton {
  const char* label;
  const char* tip;
  editor::Tool tool;
};

constexpr ToolButton kTools[] = {
    {"Select", "Q: click a point (Shift adds), drag a box; Esc clears", editor::Tool::select},
    {"Place", "P: click the skin for a point; Shift: constraint, Ctrl: inflation", editor::Tool::spawn_standard},
    {"Move", "G: drag the selected points at rest", editor::Tool::move_points},
    {"Pose", "R: drag a joint up or down to turn it; Shift: its second DOF", editor::Tool::pose_joint},
    {"Joint", "J: drag a joint's rest centre", editor::Tool::move_joint},
    {"Wrinkle", "K: Ctrl+click a wrinkle's point to edit that wrinkle, then click points (or drag a box)", editor::Tool::wrinkle},
};

/// The Wrinkle tool's steps, with their keys.
constexpr std::pair<editor::WrinkleStep, const char*> kSteps[] = {
    {editor::WrinkleStep::line, "line (L)"}, {editor::WrinkleStep::influenced, "influenced (I)"}, {editor::WrinkleStep::axis, "axis (A)"}, {editor::WrinkleStep::inflation, "inflation (N)"}};

bool is_active(const ToolButton& button, editor::Tool tool) {
  if (button.tool == editor::Tool::spawn_standard)
    return tool == editor::Tool::spawn_standard || tool == editor::Tool::spawn_constraint || tool == editor::Tool::spawn_inflation;
  return button.tool == tool;
}

}  // namespace

void tools_panel(const editor::EditorState& state, const PanelRect& rect, Actions& actions) {
  begin_side_panel("Tools", rect, PanelRole::tools, actions);
  int n = 0;
  for (const ToolButton& button : kTools) {
    if (n++ % 3) ImGui::SameLine();
    const bool active = is_active(button, state.tool);
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(button.label, {rect.width / 3.4f, 0}))
      actions.add([tool = button.tool, label = button.label](Workspace& w) {
        w.editor().set_tool(tool);
        w.note(std::string(label) + " tool");
      });
    if (active) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", button.tip);
  }
  ImGui::BeginDisabled(state.selection.points.empty());
  if (ImGui::Button("Delete", {rect.width / 3.4f, 0}))
    actions.add([ids = state.selection.points](Workspace& w) { w.edit(editor::delete_points(ids), EditKind::rest); });
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Auto-rig", {rect.width / 3.4f, 0})) actions.add([](Workspace& w) { w.autorig(); });
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Replace the rig by the paper's rig for this mesh and skeleton (one undo step)");
  if (state.tool == editor::Tool::wrinkle) {
    if (state.selection.wrinkle) ImGui::Text("editing wrinkle %s:", state.selection.wrinkle->c_str());
    else ImGui::TextDisabled("Ctrl+click a wrinkle's point to edit it");
    int n = 0;
    for (const auto& [step, label] : kSteps) {
      if (n++ % 2) ImGui::SameLine(rect.width / 2);
      if (ImGui::RadioButton(label, state.wrinkle_step == step)) actions.add([step = step](Workspace& w) { w.editor().set_wrinkle_step(step); });
    }
  }
  ImGui::End();
}

}  // namespace handrig::ui
