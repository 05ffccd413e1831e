// The outliner: the skeleton as a tree, the wrinkles, the control points by kind; clicking an
// entry selects it (Ctrl or Shift adds a point to the selection).
#include <imgui.h>

#include <algorithm>
#include <string>

#include "editor/rig_lookup.h"
#include "ui/panel_widgets.h"
#include "ui/panels.h"

namespace handrig::ui {
namespace {

void joint_node(const editor::EditorState& state, int j, Actions& actions) {
  const Skeleton& skeleton = state.rig().skeleton;
  const Joint& joint = skeleton.joint(j);
  bool leaf = true;
  for (std::size_t c = 0; c < skeleton.size(); ++c)
    if (skeleton.joint(static_cast<int>(c)).parent == j) leaf = false;
  ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_DefaultOpen | ImGuiTreeNodeFlags_SpanAvailWidth;
  if (leaf) flags |= ImGuiTreeNodeFlags_Leaf;
  if (state.selection.joint == joint.name) flags |= ImGuiTreeNodeFlags_Selected;
  const bool open = ImGui::TreeNodeEx(joint.name.c_str(), flags);
  if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen())
    actions.add([name = joint.name](Workspace& w) { w.editor().select_joint(name); });
  if (!open) return;
  for (std::size_t c = 0; c < skeleton.size(); ++c)
    if (skeleton.joint(static_cast<int>(c)).parent == j) joint_node(state, static_cast<int>(c), actions);
  ImGui::TreePop();
}

void wrinkle_list(const editor::EditorState& state, Actions& actions) {
  for (const Wrinkle& w : state.rig().wrinkles) {
    const std::string label = w.name + "  (" + editor::wrinkle_label(w) + ", " + std::to_string(w.wrinkle_points.size()) +
                              " line, " + std::to_string(w.influenced_points.size()) + " influenced)";
    if (ImGui::Selectable(label.c_str(), state.selection.wrinkle == w.name))
      actions.add([name = w.name](Workspace& ws) { ws.editor().select_wrinkle(name); });
    // A row wider than the panel: the whole of it on hover (and the panel's edge drags wider).
    if (ImGui::IsItemHovered() && ImGui::CalcTextSize(label.c_str()).x > ImGui::GetContentRegionAvail().x)
      ImGui::SetTooltip("%s", label.c_str());
  }
  if (state.rig().wrinkles.empty()) hint("none yet: select points, then Properties > Wrinkle");
}

/// Ids of the points no wrinkle names (posing never moves them).
std::vector<int> points_in_no_wrinkle(const Rig& rig) {
  std::vector<int> free;
  for (const RigPoint& p : rig.points) {
    const bool used = std::any_of(rig.wrinkles.begin(), rig.wrinkles.end(), [&](const Wrinkle& w) {
      return editor::contains(w.wrinkle_points, p.id) || editor::contains(w.influenced_points, p.id) || w.inflation_point == p.id;
    });
    if (!used) free.push_back(p.id);
  }
  return free;
}

void point_list(const editor::EditorState& state, Actions& actions) {
  const Rig& rig = state.rig();
  int counts[3] = {0, 0, 0};
  for (const RigPoint& p : rig.points) ++counts[static_cast<int>(p.kind)];
  ImGui::TextWrapped("%d standard, %d constraint, %d inflation", counts[0], counts[1], counts[2]);
  const std::vector<int> free = points_in_no_wrinkle(rig);
  if (!free.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{1.0f, 0.75f, 0.3f, 1});
    ImGui::TextWrapped("%zu in no wrinkle (posing never moves them)", free.size());
    ImGui::PopStyleColor();
    same_line_if_fits("select");
    if (ImGui::SmallButton("select")) actions.add([free](Workspace& w) { w.editor().select_points(free); });
  }
  if (!ImGui::TreeNode("points", "All %zu points", rig.points.size())) return;
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(rig.points.size()));
  while (clipper.Step())
    for (int k = clipper.DisplayStart; k < clipper.DisplayEnd; ++k) {
      const RigPoint& p = rig.points[k];
      const std::string label = std::to_string(p.id) + "  " + to_string(p.kind);
      if (ImGui::Selectable(label.c_str(), editor::contains(state.selection.points, p.id))) {
        const bool add = ImGui::GetIO().KeyCtrl || ImGui::GetIO().KeyShift;
        actions.add([id = p.id, add](Workspace& w) {
          if (add) w.editor().add_to_selection({id});
          else w.editor().select_points({id});
        });
      }
    }
  ImGui::TreePop();
}

}  // namespace

void outliner_panel(const editor::EditorState& state, const PanelRect& rect, Actions& actions) {
  begin_side_panel("Outliner", rect, PanelRole::outliner, actions);
  if (ImGui::CollapsingHeader("Skeleton", ImGuiTreeNodeFlags_DefaultOpen)) {
    const Skeleton& skeleton = state.rig().skeleton;
    for (std::size_t j = 0; j < skeleton.size(); ++j)
      if (skeleton.joint(static_cast<int>(j)).parent < 0) joint_node(state, static_cast<int>(j), actions);
  }
  if (ImGui::CollapsingHeader("Wrinkles", ImGuiTreeNodeFlags_DefaultOpen)) wrinkle_list(state, actions);
  if (ImGui::CollapsingHeader("Control points", ImGuiTreeNodeFlags_DefaultOpen)) point_list(state, actions);
  ImGui::End();
}

}  // namespace handrig::ui
