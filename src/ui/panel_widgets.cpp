#include "ui/panel_widgets.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "ui/workspace.h"

namespace handrig::ui {

bool buffered_drag(const char* label, float* values, int count, PanelScratch& scratch, float speed, float min, float max,
                   const char* format) {
  const ImGuiID id = ImGui::GetID(label);
  float shown[4];
  std::copy_n(scratch.active_widget == id ? scratch.active_value.data() : values, count, shown);
  ImGui::DragScalarN(label, ImGuiDataType_Float, shown, count, speed, min < max ? &min : nullptr, min < max ? &max : nullptr,
                     format);
  const bool done = ImGui::IsItemDeactivatedAfterEdit();
  if (ImGui::IsItemActive()) {
    scratch.active_widget = id;
    std::copy_n(shown, count, scratch.active_value.data());
  } else if (scratch.active_widget == id) {
    scratch.active_widget = 0;
  }
  if (done) std::copy_n(shown, count, values);
  return done;
}

void begin_side_panel(const char* name, const PanelRect& rect, PanelRole role, Actions& actions) {
  ImGui::SetNextWindowPos({rect.x, rect.y});
  ImGui::SetNextWindowSize({rect.width, rect.height});
  ImGui::Begin(name, nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
  // A drag of an edge shows in the size Begin leaves (its manual resize comes after ours).
  const ImVec2 size = ImGui::GetWindowSize();
  const bool changed = std::abs(size.x - rect.width) > 0.5f || std::abs(size.y - rect.height) > 0.5f;
  if (changed && ImGui::IsMouseDown(ImGuiMouseButton_Left))
    actions.add([role, rect, size](Workspace& w) {
      const float width = std::abs(size.x - rect.width) > 0.5f ? size.x : rect.width;
      const float height = std::abs(size.y - rect.height) > 0.5f ? size.y : rect.height;
      w.panel_sizes = resized(w.panel_sizes, role, rect, width, height, w.panel_column);
    });
}

void same_line_if_fits(const char* label) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float last_right = ImGui::GetItemRectMax().x;
  const float right_edge = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  const float width = ImGui::CalcTextSize(label, nullptr, true).x + style.FramePadding.x * 2;
  if (last_right + style.ItemSpacing.x + width <= right_edge) ImGui::SameLine();
}

void hint(const char* text) {
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", text);
  ImGui::PopStyleColor();
}

}  // namespace handrig::ui
