// The Wrinkle section: a new wrinkle from the selected points, and the selected wrinkle's line,
// influenced set, axis, inflation point and curve.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <string>

#include "editor/wrinkle_commands.h"
#include "ui/panel_widgets.h"
#include "ui/panels.h"

namespace handrig::ui {
namespace {

void new_wrinkle_form(const editor::EditorState& state, PanelScratch& scratch, Actions& actions) {
  const Skeleton& skeleton = state.rig().skeleton;
  if (skeleton.size() == 0) return;
  if (state.selection.points.size() < 2) return hint("select two or more points to make them a new wrinkle's line");
  hint("New wrinkle, its line the selected points in order:");
  ImGui::InputTextWithHint("name", "e.g. index_pip", &scratch.wrinkle_name);
  scratch.wrinkle_joint = std::clamp(scratch.wrinkle_joint, 0, static_cast<int>(skeleton.size()) - 1);
  const Joint& joint = skeleton.joint(scratch.wrinkle_joint);
  if (ImGui::BeginCombo("joint", joint.name.c_str())) {
    for (std::size_t j = 0; j < skeleton.size(); ++j)
      if (ImGui::Selectable(skeleton.joint(static_cast<int>(j)).name.c_str(), static_cast<int>(j) == scratch.wrinkle_joint)) {
        scratch.wrinkle_joint = static_cast<int>(j);
        scratch.wrinkle_dof = 0;
      }
    ImGui::EndCombo();
  }
  scratch.wrinkle_dof = std::clamp(scratch.wrinkle_dof, 0, static_cast<int>(joint.dofs.size()));
  if (ImGui::BeginCombo("DOF", scratch.wrinkle_dof == 0 ? "all" : joint.dofs[scratch.wrinkle_dof - 1].name.c_str())) {
    if (ImGui::Selectable("all", scratch.wrinkle_dof == 0)) scratch.wrinkle_dof = 0;
    for (std::size_t d = 0; d < joint.dofs.size(); ++d)
      if (ImGui::Selectable(joint.dofs[d].name.c_str(), scratch.wrinkle_dof == static_cast<int>(d) + 1))
        scratch.wrinkle_dof = static_cast<int>(d) + 1;
    ImGui::EndCombo();
  }
  ImGui::BeginDisabled(scratch.wrinkle_name.empty());
  if (ImGui::Button("Create wrinkle from selection")) {
    std::optional<std::string> dof;
    if (scratch.wrinkle_dof > 0) dof = joint.dofs[scratch.wrinkle_dof - 1].name;
    actions.add([name = scratch.wrinkle_name, joint = joint.name, dof, line = state.selection.points](Workspace& w) {
      w.edit(editor::create_wrinkle(name, joint, dof, line), EditKind::rest);
    });
  }
  ImGui::EndDisabled();
}

void membership_buttons(const Wrinkle& w, const std::vector<int>& selected, Actions& actions) {
  using editor::WrinkleRole;
  ImGui::BeginDisabled(selected.empty());
  const auto button = [&](const char* label, auto make) {
    if (ImGui::Button(label)) actions.add([make, name = w.name, selected](Workspace& ws) { ws.edit(make(name, selected), EditKind::rest); });
  };
  button("+ line", [](const std::string& n, const std::vector<int>& ids) { return editor::add_to_wrinkle(n, WrinkleRole::line, ids); });
  same_line_if_fits("- line");
  button("- line", [](const std::string& n, const std::vector<int>& ids) { return editor::remove_from_wrinkle(n, WrinkleRole::line, ids); });
  button("+ influenced", [](const std::string& n, const std::vector<int>& ids) { return editor::add_to_wrinkle(n, WrinkleRole::influenced, ids); });
  same_line_if_fits("- influenced");
  button("- influenced", [](const std::string& n, const std::vector<int>& ids) { return editor::remove_from_wrinkle(n, WrinkleRole::influenced, ids); });
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("the selected points join or leave the line or influenced set");

  ImGui::BeginDisabled(selected.size() != 2);
  if (ImGui::Button("Axis: the 2 selected"))
    actions.add([name = w.name, a = selected[0], b = selected[1]](Workspace& ws) {
      ws.edit(editor::set_axis_points(name, a, b), EditKind::rest);
    });
  ImGui::EndDisabled();
  same_line_if_fits("Inflation: the 1");
  ImGui::BeginDisabled(selected.size() != 1);
  if (ImGui::Button("Inflation: the 1"))
    actions.add([name = w.name, id = selected[0]](Workspace& ws) {
      ws.edit(editor::set_inflation_point(name, id), EditKind::rest);
    });
  ImGui::EndDisabled();
}

/// The line in its order, each point with up and down buttons (the curve follows this order).
void line_order(const Wrinkle& w, Actions& actions) {
  if (!ImGui::TreeNode("line order")) return;
  const int n = static_cast<int>(w.wrinkle_points.size());
  for (int k = 0; k < n; ++k) {
    const int id = w.wrinkle_points[k];
    ImGui::PushID(k);
    ImGui::Text("%2d: point %d", k + 1, id);
    ImGui::SameLine();
    ImGui::BeginDisabled(k == 0);
    if (ImGui::ArrowButton("up", ImGuiDir_Up))
      actions.add([name = w.name, id, k](Workspace& ws) { ws.edit(editor::move_in_wrinkle_line(name, id, k - 1), EditKind::rest); });
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(k == n - 1);
    if (ImGui::ArrowButton("down", ImGuiDir_Down))
      actions.add([name = w.name, id, k](Workspace& ws) { ws.edit(editor::move_in_wrinkle_line(name, id, k + 1), EditKind::rest); });
    ImGui::EndDisabled();
    ImGui::PopID();
  }
  ImGui::TreePop();
}

void selected_wrinkle(const editor::EditorState& state, const Wrinkle& w, PanelScratch& scratch, Actions& actions) {
  ImGui::Separator();
  ImGui::Text("%s", w.name.c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("joint %s%s", w.joint.c_str(), w.dof ? ("." + *w.dof).c_str() : " (all DOFs)");
  ImGui::Text("%zu line points, %zu influenced", w.wrinkle_points.size(), w.influenced_points.size());
  if (w.axis_points) ImGui::Text("axis: point %d to point %d", w.axis_points->first, w.axis_points->second);
  else if (w.axis_from) ImGui::Text("axis: from wrinkle %s", w.axis_from->c_str());
  bool closed = w.closed;
  if (ImGui::Checkbox("closed line", &closed))
    actions.add([name = w.name, closed](Workspace& ws) { ws.edit(editor::set_wrinkle_closed(name, closed), EditKind::rest); });
  ImGui::SameLine();
  if (ImGui::Button("Select its line"))
    actions.add([ids = w.wrinkle_points](Workspace& ws) { ws.editor().select_points(ids); });
  membership_buttons(w, state.selection.points, actions);
  line_order(w, actions);
  if (w.inflation_point) {
    ImGui::Text("inflation point %d", *w.inflation_point);
    ImGui::SameLine();
    if (ImGui::SmallButton("remove"))
      actions.add([name = w.name](Workspace& ws) { ws.edit(editor::set_inflation_point(name, std::nullopt), EditKind::rest); });
    inflation_curve_editor(state, w, scratch, actions);
  }
  if (ImGui::Button("Delete wrinkle"))
    actions.add([name = w.name](Workspace& ws) { ws.edit(editor::delete_wrinkle(name), EditKind::rest); });
}

}  // namespace

void wrinkle_properties(const editor::EditorState& state, PanelScratch& scratch, Actions& actions) {
  new_wrinkle_form(state, scratch, actions);
  const std::optional<int> k = state.selection.wrinkle ? state.rig().wrinkle_index(*state.selection.wrinkle) : std::nullopt;
  if (k) selected_wrinkle(state, state.rig().wrinkles[*k], scratch, actions);
  else hint("no wrinkle selected (click one in the Outliner)");
}

}  // namespace handrig::ui
