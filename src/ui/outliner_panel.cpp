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

/// The wrinkles as a table, as Blender's outliner shows an item's name with its details in columns:
/// the name (a row spanning the columns, selected by a click), the joint (and DOF) it turns with,
/// the points on its line, the points it influences. Each column is as wide as its widest entry,
/// so the rows fit the default side column; past that, the table's edge cuts the counts and a
/// hover gives the whole row.
void wrinkle_list(const editor::EditorState& state, Actions& actions) {
  const std::vector<Wrinkle>& wrinkles = state.rig().wrinkles;
  if (wrinkles.empty()) return hint("none yet: select points, then Properties > Wrinkle");
  if (!ImGui::BeginTable("wrinkles", 4, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) return;
  ImGui::TableSetupColumn("wrinkle");
  ImGui::TableSetupColumn("joint");
  ImGui::TableSetupColumn("line");
  ImGui::TableSetupColumn("infl.");
  ImGui::TableHeadersRow();
  for (const Wrinkle& w : wrinkles) {
    const std::string joint = editor::wrinkle_label(w);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    if (ImGui::Selectable(w.name.c_str(), state.selection.wrinkle == w.name, ImGuiSelectableFlags_SpanAllColumns))
      actions.add([name = w.name](Workspace& ws) { ws.editor().select_wrinkle(name); });
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s: turns with %s; %zu points on its line, %zu influenced", w.name.c_str(), joint.c_str(),
                        w.wrinkle_points.size(), w.influenced_points.size());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(joint.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%zu", w.wrinkle_points.size());
    ImGui::TableNextColumn();
    ImGui::Text("%zu", w.influenced_points.size());
  }
  ImGui::EndTable();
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
