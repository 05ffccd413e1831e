// The Timeline: play / pause and loop, the cursor's time (drag to scrub), a strip with a diamond
// per key time (click: go there; drag: move those keys), Key (the selected joint, or all), Key all,
// Delete keys at the cursor, the interpolation of new keys, Save beside the rig. A window of its
// own between the side columns, above the status bar; it can be moved and resized.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "editor/animation_edit.h"
#include "ui/panels.h"

namespace handrig::ui {
namespace {

constexpr float kDiamond = 6;

/// The strip of key diamonds over [0, length] seconds; a click or drag on one acts on its time.
void key_strip(const Workspace& workspace, double length, PanelScratch& scratch, Actions& actions) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = std::max(50.0f, ImGui::GetContentRegionAvail().x), height = ImGui::GetFrameHeight();
  ImGui::InvisibleButton("##keys", {width, height});
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(origin, {origin.x + width, origin.y + height}, IM_COL32(40, 42, 48, 255));
  const auto x_of = [&](double t) { return origin.x + static_cast<float>(t / length) * width; };
  const float cursor = x_of(workspace.animation_time);
  draw->AddLine({cursor, origin.y}, {cursor, origin.y + height}, IM_COL32(255, 120, 80, 255), 2);
  const float mid = origin.y + height / 2;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  for (const double t : editor::key_times(workspace.animation)) {
    const float x = x_of(t);
    const bool at_cursor = std::abs(t - workspace.animation_time) < editor::kKeyTimeTolerance;
    const ImU32 colour = at_cursor ? IM_COL32(255, 210, 80, 255) : IM_COL32(230, 230, 230, 255);
    draw->AddQuadFilled({x, mid - kDiamond}, {x + kDiamond, mid}, {x, mid + kDiamond}, {x - kDiamond, mid}, colour);
    if (ImGui::IsItemClicked() && std::abs(mouse.x - x) <= kDiamond) scratch.dragged_key = t;
  }
  if (ImGui::IsItemClicked() && !scratch.dragged_key)
    actions.add([t = std::clamp((mouse.x - origin.x) / width, 0.0f, 1.0f) * length](Workspace& w) { w.scrub(t), w.end_drag(); });
  if (scratch.dragged_key && ImGui::IsItemDeactivated()) {
    const double to = std::round(std::clamp((mouse.x - origin.x) / width, 0.0f, 1.0f) * length * 100) / 100;
    const double from = *scratch.dragged_key;
    scratch.dragged_key.reset();
    if (std::abs(to - from) < editor::kKeyTimeTolerance) actions.add([from](Workspace& w) { w.scrub(from), w.end_drag(); });
    else actions.add([from, to](Workspace& w) { w.move_keys(from, to); });
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("diamonds: key times (click one to go there, drag it to move those keys)");
}

}  // namespace

void timeline_panel(const Workspace& workspace, const PanelRect& rect, PanelScratch& scratch, Actions& actions) {
  ImGui::SetNextWindowPos({rect.x, rect.y}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({rect.width, rect.height}, ImGuiCond_FirstUseEver);
  ImGui::Begin("Timeline", nullptr, ImGuiWindowFlags_NoCollapse);
  const double duration = animation_duration(workspace.animation);
  const double length = std::max({1.0, duration + 0.5, workspace.animation_time});
  if (ImGui::Button(workspace.playing ? "Pause" : "Play")) actions.add([](Workspace& w) { w.toggle_play(); });
  ImGui::SameLine();
  bool loop = workspace.looping;
  if (ImGui::Checkbox("loop", &loop)) actions.add([loop](Workspace& w) { w.looping = loop; });
  ImGui::SameLine();
  if (ImGui::Button("Key")) actions.add([](Workspace& w) { w.key_here(false); });
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("key the selected joint's DOFs at the cursor (all joints when none is selected)");
  ImGui::SameLine();
  if (ImGui::Button("Key all")) actions.add([](Workspace& w) { w.key_here(true); });
  ImGui::SameLine();
  if (ImGui::Button("Delete keys")) actions.add([](Workspace& w) { w.delete_keys_here(); });
  ImGui::SameLine();
  int interpolation = static_cast<int>(workspace.key_interpolation);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
  if (ImGui::Combo("##interpolation", &interpolation, "linear\0smooth\0step\0"))
    actions.add([interpolation](Workspace& w) { w.key_interpolation = static_cast<Interpolation>(interpolation); });
  ImGui::SameLine();
  if (ImGui::Button("Save")) actions.add([](Workspace& w) { w.save_animation(); });
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", editor::animation_path_for(workspace.state().document().path).c_str());
  ImGui::SameLine();
  ImGui::Text("%.2f / %.2f s, %zu tracks", workspace.animation_time, duration, workspace.animation.tracks.size());
  float time = static_cast<float>(workspace.animation_time);
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::SliderFloat("##time", &time, 0.0f, static_cast<float>(length), "%.2f s"))
    actions.add([time](Workspace& w) { w.scrub(std::round(time * 100) / 100); });
  if (ImGui::IsItemDeactivated()) actions.add([](Workspace& w) { w.end_drag(); });
  key_strip(workspace, length, scratch, actions);
  ImGui::End();
}

}  // namespace handrig::ui
