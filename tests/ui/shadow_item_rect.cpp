#include "shadow_item_rect.h"

#include <imgui_internal.h>

#include <stdexcept>

namespace handrig::ui_test {

ImGuiID id_in(const char* window, std::initializer_list<IdStep> path) {
  ImGuiWindow* w = ImGui::FindWindowByName(window);
  if (!w) throw std::runtime_error(std::string("no ImGui window ") + window);
  ImGuiID seed = w->IDStack.back();
  for (const IdStep& step : path) {
    if (const std::string* label = std::get_if<std::string>(&step.step)) seed = ImHashStr(label->c_str(), 0, seed);
    else if (const int* n = std::get_if<int>(&step.step)) seed = ImHashData(n, sizeof *n, seed);
    else {
      const void* pointer = std::get<const void*>(step.step);
      seed = ImHashData(&pointer, sizeof pointer, seed);
    }
  }
  return seed;
}

std::optional<ItemRect> item_rect(ShadowPanels& shadow, const char* window, ImGuiID wanted) {
  ImGuiWindow* w = ImGui::FindWindowByName(window);
  if (!w) return std::nullopt;
  const ImVec2 from = w->Pos, to{w->Pos.x + w->Size.x, w->Pos.y + w->Size.y};
  std::optional<ItemRect> found;
  for (float y = from.y + 2; y < to.y && !found; y += 3)
    for (float x = from.x + 2; x < to.x && !found; x += 4) {
      if (shadow.frame({x, y}, false) != wanted) continue;
      ItemRect r{x, y, x, y};
      while (r.x0 - 1 > from.x && shadow.frame({r.x0 - 1, y}, false) == wanted) r.x0 -= 1;
      while (r.x1 + 1 < to.x && shadow.frame({r.x1 + 1, y}, false) == wanted) r.x1 += 1;
      const float cx = (r.x0 + r.x1) / 2;
      while (r.y0 - 1 > from.y && shadow.frame({cx, r.y0 - 1}, false) == wanted) r.y0 -= 1;
      while (r.y1 + 1 < to.y && shadow.frame({cx, r.y1 + 1}, false) == wanted) r.y1 += 1;
      found = r;
    }
  shadow.frame({-1, -1}, false);
  return found;
}

std::optional<ItemRect> item_rect(ShadowPanels& shadow, const char* window, const char* label) {
  if (!ImGui::FindWindowByName(window)) return std::nullopt;
  return item_rect(shadow, window, id_in(window, {std::string(label)}));
}

}  // namespace handrig::ui_test
