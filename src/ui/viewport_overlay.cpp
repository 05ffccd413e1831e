#include "ui/viewport_overlay.h"

#include <imgui.h>

#include <cstdio>

#include "editor/joint_gizmo.h"
#include "editor/shown_angle.h"

namespace handrig::ui {
namespace {

constexpr int kRingSegments = 72;
constexpr ImU32 kRingColours[2] = {IM_COL32(235, 80, 70, 255), IM_COL32(70, 150, 245, 255)};
constexpr ImU32 kActiveColour = IM_COL32(255, 235, 120, 255);

/// Window pixels (framebuffer) -> ImGui's display units.
std::optional<ImVec2> screen_of(const editor::EditorState& state, const glm::dvec3& world) {
  const auto sp = view::project(state.view.camera, state.view.viewport, world);
  if (!sp) return std::nullopt;
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  return ImVec2{static_cast<float>(sp->pixel.x) / scale.x, static_cast<float>(sp->pixel.y) / scale.y};
}

/// The ring from `from` to `to` degrees as a polyline.
void draw_arc(ImDrawList* draw, const editor::EditorState& state, const editor::GizmoRing& ring, double from, double to,
              ImU32 colour, float thickness) {
  const int n = std::max(2, static_cast<int>(kRingSegments * std::abs(to - from) / 360.0));
  std::vector<ImVec2> points;
  for (int s = 0; s <= n; ++s)
    if (const auto p = screen_of(state, ring.at(from + (to - from) * s / n))) points.push_back(*p);
  if (points.size() >= 2) draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, ImDrawFlags_None, thickness);
}

}  // namespace

void draw_joint_gizmo(const Workspace& workspace, const ViewportController& viewport) {
  const editor::EditorState& state = workspace.state();
  if (state.tool != editor::Tool::pose_joint || workspace.display.show_rest || !state.selection.joint) return;
  const std::optional<int> j = state.rig().skeleton.find(*state.selection.joint);
  if (!j) return;
  const editor::RingDrag* drag = viewport.ring_drag();
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  for (const editor::GizmoRing& ring : editor::joint_rings(state, *j)) {
    const bool active = drag && drag->ring().dof == ring.dof;
    const ImU32 colour = active ? kActiveColour : kRingColours[ring.dof];
    draw_arc(draw, state, ring, 0, 360, (colour & 0x00FFFFFF) | (110u << 24), 1.5f);  // the whole turn, faint
    draw_arc(draw, state, ring, ring.min, ring.max, colour, active ? 4.f : 3.f);     // what the limits allow
    if (const auto c = screen_of(state, ring.center), m = screen_of(state, ring.at(ring.angle)); c && m) {
      draw->AddLine(*c, *m, colour, 1.5f);
      draw->AddCircleFilled(*m, active ? 6.f : 4.5f, colour);
      draw->AddCircle(*m, active ? 6.f : 4.5f, IM_COL32(20, 20, 20, 255), 0, 1.5f);
    }
  }
  if (!drag) return;
  const Joint& joint = state.rig().skeleton.joint(*j);
  const editor::GizmoRing& ring = drag->ring();
  char text[160];
  std::snprintf(text, sizeof text, "%s.%s  %.1f deg  (%.0f..%.0f)", joint.name.c_str(), joint.dofs[ring.dof].name.c_str(),
                editor::shown_angle(state.angles()[*j][ring.dof]), ring.min, ring.max);
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const ImVec2 at{mouse.x + 16, mouse.y + 12};
  const ImVec2 size = ImGui::CalcTextSize(text);
  ImDrawList* front = ImGui::GetForegroundDrawList();
  front->AddRectFilled({at.x - 4, at.y - 2}, {at.x + size.x + 4, at.y + size.y + 2}, IM_COL32(20, 20, 24, 220), 3.f);
  front->AddText(at, kActiveColour, text);
}

}  // namespace handrig::ui
