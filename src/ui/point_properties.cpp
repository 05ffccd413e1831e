// Properties of the selected control points: kind, weight, position, wrinkle membership.
#include <imgui.h>

#include <string>

#include "editor/point_commands.h"
#include "editor/rig_lookup.h"
#include "ui/panel_widgets.h"
#include "ui/panels.h"

namespace handrig::ui {
namespace {

/// "line (axis)", "influenced", "inflation" for each role `id` has in `w`; "" for none.
std::string roles_of(const Wrinkle& w, int id) {
  std::string roles;
  const auto add = [&](const char* role) { roles += (roles.empty() ? "" : ", ") + std::string(role); };
  if (editor::contains(w.wrinkle_points, id))
    add(w.axis_points && (w.axis_points->first == id || w.axis_points->second == id) ? "line (axis)" : "line");
  if (editor::contains(w.influenced_points, id)) add("influenced");
  if (w.inflation_point == id) add("inflation");
  return roles;
}

void membership(const Rig& rig, const std::vector<int>& ids) {
  ImGui::TextDisabled("In wrinkles:");
  bool any = false;
  for (const Wrinkle& w : rig.wrinkles) {
    int line = 0, influenced = 0, inflation = 0;
    for (const int id : ids) {
      line += editor::contains(w.wrinkle_points, id);
      influenced += editor::contains(w.influenced_points, id);
      inflation += w.inflation_point == id;
    }
    if (line + influenced + inflation == 0) continue;
    any = true;
    ImGui::Bullet();
    if (ids.size() == 1) ImGui::TextWrapped("%s: %s", w.name.c_str(), roles_of(w, ids[0]).c_str());
    else ImGui::TextWrapped("%s: %d line, %d influenced, %d inflation", w.name.c_str(), line, influenced, inflation);
  }
  if (!any) hint(ids.size() == 1 ? "none: posing does not move it" : "none: posing does not move them");
}

}  // namespace

void point_properties(const editor::EditorState& state, PanelScratch& scratch, Actions& actions) {
  const std::vector<int>& ids = state.selection.points;
  if (ids.empty()) {
    hint("none selected (Select tool: click, Shift-click, drag a box)");
    return;
  }
  const Rig& rig = state.rig();
  const int first = editor::point_index_of(rig, ids[0]);
  const RigPoint& p = rig.points[first];
  if (ids.size() == 1) ImGui::Text("point %d", p.id);
  else ImGui::Text("%zu points (values of point %d)", ids.size(), p.id);

  int kind = static_cast<int>(p.kind);
  if (ImGui::Combo("kind", &kind, "standard\0constraint\0inflation\0"))
    actions.add([ids, kind](Workspace& w) { w.edit(editor::set_point_kind(ids, static_cast<PointKind>(kind)), EditKind::rest); });

  float weight = static_cast<float>(p.weight);
  if (buffered_drag("weight", &weight, 1, scratch, 0.01f, 0.01f, 100.0f, "%.3f"))
    actions.add([ids, weight](Workspace& w) { w.edit(editor::set_point_weight(ids, weight), EditKind::rest); });
  if (p.kind == PointKind::Inflation)
    ImGui::TextDisabled("posed weight %.3f (its wrinkle's curve)", state.control_pose().weights[first]);

  if (ids.size() == 1) {
    float position[3] = {static_cast<float>(p.position.x), static_cast<float>(p.position.y), static_cast<float>(p.position.z)};
    // The three fields leave room for their label (the default width ran it past the column).
    ImGui::SetNextItemWidth(-(ImGui::CalcTextSize("rest position").x + ImGui::GetStyle().ItemInnerSpacing.x));
    if (buffered_drag("rest position", position, 3, scratch, 0.01f))
      actions.add([id = p.id, position](Workspace& w) {
        w.edit(editor::move_points({{id, glm::dvec3{position[0], position[1], position[2]}}}), EditKind::rest);
      });
    if (p.vertex) ImGui::TextDisabled("on vertex %d", *p.vertex);
    if (p.triangle) {
      // Two lines: as one it ran past the default side column (and wrapping split the number).
      ImGui::TextDisabled("spawned on triangle %d,", *p.triangle);
      ImGui::TextDisabled("offset %.3f", p.offset.value_or(0));
    }
  }
  membership(rig, ids);
}

}  // namespace handrig::ui
