#include "ui/panel_widgets.h"

#include <imgui.h>

#include <algorithm>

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

void hint(const char* text) {
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", text);
  ImGui::PopStyleColor();
}

}  // namespace handrig::ui
