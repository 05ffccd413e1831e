// The inflation curve of a wrinkle as a plot: weight against the joint angle, knots that drag
// (the edit becomes one command when the mouse is released), the current angle marked.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "editor/wrinkle_commands.h"
#include "ui/panel_widgets.h"
#include "ui/panels.h"

namespace handrig::ui {
namespace {

constexpr float kKnotRadius = 4;
constexpr float kGrabRadius = 9;

/// The plot's ranges: the DOF's limits and the knots' angles; weights from 0 to above the largest.
struct PlotRange {
  double angle_lo, angle_hi, weight_hi;
};

PlotRange range_of(const InflationCurve& curve, const Dof& dof) {
  PlotRange r{std::min(dof.min, curve.front().first), std::max(dof.max, curve.back().first), 1};
  for (const auto& [a, w] : curve) r.weight_hi = std::max(r.weight_hi, w * 1.25);
  if (r.angle_hi <= r.angle_lo) r.angle_hi = r.angle_lo + 1;
  return r;
}

/// The DOF whose angle drives the curve (the wrinkle's, or its joint's first) and its index.
std::pair<int, int> driving_dof(const Rig& rig, const Wrinkle& w) {
  const int j = *rig.skeleton.find(w.joint);
  const int d = w.dof ? rig.skeleton.find_dof(j, *w.dof).value_or(0) : 0;
  return {j, d};
}

}  // namespace

void inflation_curve_editor(const editor::EditorState& state, const Wrinkle& w, PanelScratch& scratch, Actions& actions) {
  if (w.inflation_curve.empty() || !state.rig().skeleton.find(w.joint)) return;
  const auto [j, d] = driving_dof(state.rig(), w);
  const Dof& dof = state.rig().skeleton.joint(j).dofs[d];
  const ImGuiID id = ImGui::GetID("inflation curve");
  InflationCurve curve = w.inflation_curve;
  const bool dragging = scratch.active_widget == id;
  const int knot = dragging ? static_cast<int>(scratch.active_value[0]) : -1;
  if (dragging && knot < static_cast<int>(curve.size())) curve[knot] = {scratch.active_value[1], scratch.active_value[2]};
  const PlotRange r = range_of(w.inflation_curve, dof);

  hint(("inflation weight over " + w.joint + "." + dof.name + " (drag the knots)").c_str());  // wrapped: it ran past the column
  const ImVec2 size{ImGui::GetContentRegionAvail().x, 110};
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("inflation curve", size);
  const auto to_screen = [&](double angle, double weight) {
    return ImVec2{origin.x + static_cast<float>((angle - r.angle_lo) / (r.angle_hi - r.angle_lo)) * size.x,
                  origin.y + size.y - static_cast<float>(weight / r.weight_hi) * size.y};
  };
  const ImVec2 mouse = ImGui::GetIO().MousePos;

  if (ImGui::IsItemActivated()) {
    for (std::size_t k = 0; k < curve.size(); ++k) {
      const ImVec2 p = to_screen(curve[k].first, curve[k].second);
      if (std::hypot(p.x - mouse.x, p.y - mouse.y) <= kGrabRadius) {
        scratch.active_widget = id;
        scratch.active_value = {static_cast<float>(k), static_cast<float>(curve[k].first), static_cast<float>(curve[k].second), 0};
      }
    }
  }
  if (dragging && ImGui::IsItemActive()) {
    const double lo = knot > 0 ? curve[knot - 1].first + 0.5 : r.angle_lo;
    const double hi = knot + 1 < static_cast<int>(curve.size()) ? curve[knot + 1].first - 0.5 : r.angle_hi;
    const double angle = std::clamp(r.angle_lo + (mouse.x - origin.x) / size.x * (r.angle_hi - r.angle_lo), lo, hi);
    const double weight = std::clamp((origin.y + size.y - mouse.y) / size.y * r.weight_hi, 0.05, r.weight_hi * 2);
    scratch.active_value[1] = static_cast<float>(std::round(angle));
    scratch.active_value[2] = static_cast<float>(weight);
  }
  if (dragging && !ImGui::IsItemActive()) {
    scratch.active_widget = 0;
    actions.add([name = w.name, curve](Workspace& ws) { ws.edit(editor::set_inflation_curve(name, curve), EditKind::rest); });
  }

  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(origin, {origin.x + size.x, origin.y + size.y}, IM_COL32(30, 32, 38, 255));
  const ImVec2 one_a = to_screen(r.angle_lo, 1), one_b = to_screen(r.angle_hi, 1);
  draw->AddLine(one_a, one_b, IM_COL32(90, 90, 90, 255));  // weight 1: no inflation
  const float now = to_screen(state.angles()[j][d], 0).x;
  draw->AddLine({now, origin.y}, {now, origin.y + size.y}, IM_COL32(110, 160, 255, 200));
  ImVec2 previous = to_screen(r.angle_lo, curve.front().second);
  for (const auto& [a, weight] : curve) {
    const ImVec2 p = to_screen(a, weight);
    draw->AddLine(previous, p, IM_COL32(255, 170, 60, 255), 2);
    previous = p;
  }
  draw->AddLine(previous, to_screen(r.angle_hi, curve.back().second), IM_COL32(255, 170, 60, 255), 2);
  for (std::size_t k = 0; k < curve.size(); ++k)
    draw->AddCircleFilled(to_screen(curve[k].first, curve[k].second), kKnotRadius,
                          static_cast<int>(k) == knot ? IM_COL32(255, 255, 255, 255) : IM_COL32(255, 200, 120, 255));
  if (dragging) ImGui::SetTooltip("%.0f deg: weight %.2f", scratch.active_value[1], scratch.active_value[2]);

  if (ImGui::SmallButton("+ knot")) {
    InflationCurve more = w.inflation_curve;
    more.emplace_back(more.back().first + 30, more.back().second);
    actions.add([name = w.name, more](Workspace& ws) { ws.edit(editor::set_inflation_curve(name, more), EditKind::rest); });
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(w.inflation_curve.size() < 2);
  if (ImGui::SmallButton("- knot")) {
    InflationCurve fewer(w.inflation_curve.begin(), w.inflation_curve.end() - 1);
    actions.add([name = w.name, fewer](Workspace& ws) { ws.edit(editor::set_inflation_curve(name, fewer), EditKind::rest); });
  }
  ImGui::EndDisabled();
}

}  // namespace handrig::ui
