#include "ui/viewport_overlay.h"

#include <imgui.h>

#include <cstdio>

#include "editor/joint_gizmo.h"
#include "editor/shown_angle.h"
#include "editor/wrinkle_influence.h"
#include "render/palette.h"
#include "ui/rig_scene.h"

namespace handrig::ui {
namespace {

constexpr int kRingSegments = 72;
constexpr ImU32 kRingColours[2] = {IM_COL32(235, 80, 70, 255), IM_COL32(70, 150, 245, 255)};
constexpr ImU32 kActiveColour = IM_COL32(255, 235, 120, 255);
constexpr ImU32 kSelectedRing = IM_COL32(15, 15, 20, 255);
constexpr ImU32 kInfluencedRing = IM_COL32(235, 245, 255, 235);
constexpr std::size_t kMostRingedPoints = 2000;  // beyond this many, no rings (each needs a visibility ray)

ImU32 colour_of(render::Rgb c, int alpha = 255) {
  return IM_COL32(static_cast<int>(c.r * 255 + 0.5f), static_cast<int>(c.g * 255 + 0.5f), static_cast<int>(c.b * 255 + 0.5f), alpha);
}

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

namespace {

/// A ring of `thickness` just outside the projected sphere of control point `id` (posed), when
/// it is not hidden by the skin (or x-ray is on).
void ring_point(ImDrawList* draw, const Workspace& workspace, int id, double radius, ImU32 colour, float gap, float thickness,
                bool test_hidden) {
  const editor::EditorState& state = workspace.state();
  const auto k = state.rig().point_index(id);
  if (!k) return;
  if (test_hidden && !workspace.display.xray && !workspace.editor().point_visible(id)) return;
  const glm::dvec3 centre = state.control_pose().positions[*k];
  const auto c = screen_of(state, centre), edge = screen_of(state, centre + state.view.camera.up() * radius);
  if (!c || !edge) return;
  const float r = std::hypot(edge->x - c->x, edge->y - c->y);
  draw->AddCircle(*c, r + gap, colour, 0, thickness);
}

}  // namespace

void draw_point_rings(const Workspace& workspace, bool moving) {
  const editor::EditorState& state = workspace.state();
  if (workspace.display.show_rest || !workspace.display.controls) return;
  const double radius = OverlaySizes::for_diagonal(state.rest_box().diagonal()).point_radius;
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  if (workspace.display.influence && state.selection.wrinkle)
    if (const auto w = state.rig().wrinkle_index(*state.selection.wrinkle)) {
      const std::vector<int>& influenced = state.rig().wrinkles[*w].influenced_points;
      if (influenced.size() <= kMostRingedPoints)
        for (const int id : influenced) ring_point(draw, workspace, id, radius, kInfluencedRing, 1.5f, 1.5f, !moving);
    }
  if (state.selection.points.size() <= kMostRingedPoints)
    for (const int id : state.selection.points) ring_point(draw, workspace, id, radius, kSelectedRing, 1.0f, 3.0f, !moving);
}

void draw_legend(const Workspace& workspace, const PanelRect& view) {
  const DisplaySettings& display = workspace.display;
  if (!display.legend) return;
  namespace palette = render::palette;
  ImGui::SetNextWindowPos({view.x + 8, view.y + view.height - 8}, ImGuiCond_Always, {0, 1});
  ImGui::SetNextWindowBgAlpha(0.55f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
  if (!ImGui::Begin("Legend", nullptr, flags)) return ImGui::End();
  const float size = ImGui::GetTextLineHeight();
  const auto swatch = [&](ImU32 fill, const char* text, std::optional<ImU32> ring = std::nullopt) {
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const ImVec2 c{at.x + size * 0.5f, at.y + size * 0.5f};
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddCircleFilled(c, size * 0.36f, fill);
    if (ring) draw->AddCircle(c, size * 0.46f, *ring, 0, 2.0f);
    ImGui::Dummy({size, size});
    ImGui::SameLine();
    ImGui::TextUnformatted(text);
  };
  if (display.controls) {
    swatch(colour_of(palette::standard_point), "standard point");
    swatch(colour_of(palette::constraint_point), "constraint point (on the skin)");
    swatch(colour_of(palette::inflation_point), "inflation point");
    swatch(colour_of(palette::selected), "selected (dark ring)", kSelectedRing);
    if (display.influence) swatch(colour_of(palette::standard_point), "influenced by the wrinkle", kInfluencedRing);
  }
  if (display.unassigned) swatch(IM_COL32(0, 0, 0, 0), "in no wrinkle", colour_of(palette::flag));
  if (display.wrinkles) {
    swatch(colour_of(palette::wrinkle_line), "wrinkle line");
    swatch(colour_of(palette::marker), "wrinkle axis point");
  }
  if (display.skeleton) swatch(colour_of(palette::joint), "joint");
  if (display.cage) swatch(colour_of(palette::cage), "DFFD cage");
  if (display.influence && workspace.state().selection.wrinkle)
    ImGui::Text("skin: how far it moves when the wrinkle's\nDOF turns %.0f deg (indigo none, yellow most)", editor::kInfluenceTestDegrees);
  else if (display.heat)
    ImGui::TextUnformatted("skin: the selected point's influence\n(indigo none, yellow most)");
  ImGui::End();
}

}  // namespace handrig::ui
