#pragma once
// Where a widget of the headless panels (ShadowPanels) is, as a rectangle in window pixels, for a
// test that clicks at a point inside it other than its centre (a time on the Timeline's strip) or
// finds a widget whose ID was pushed inside a tree or a loop (the path of IDs, as ImGui hashes it).
#include <imgui.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <variant>

#include "shadow_panels.h"

namespace handrig::ui_test {

/// An item's extent, window pixels (x1, y1 the last pixels it covers).
struct ItemRect {
  float x0, y0, x1, y1;
  float centre_x() const { return (x0 + x1) / 2; }
  float centre_y() const { return (y0 + y1) / 2; }
};

/// One step of an ID path: a label ("line order", "down"), an integer (ImGui::PushID(k)) or a
/// pointer (ImGui::PushID((void*)k), as ImGui::Combo numbers its items).
struct IdStep {
  IdStep(const char* label) : step(std::string(label)) {}
  IdStep(std::string label) : step(std::move(label)) {}
  IdStep(int n) : step(n) {}
  IdStep(const void* pointer) : step(pointer) {}
  std::variant<std::string, int, const void*> step;
};

/// The ID ImGui gives the last step of `path` inside the window `window` (ShadowPanels's context).
/// Throws std::runtime_error when the window is not there.
ImGuiID id_in(const char* window, std::initializer_list<IdStep> path);

/// The ID of wrinkle `name`'s row in the Outliner (a row of outliner_panel.cpp's "wrinkles" table).
inline ImGuiID outliner_wrinkle_row(const std::string& name) { return id_in("Outliner", {"wrinkles", name}); }

/// The extent of item `id` in window `window`, scanned over that window (nullopt: not there).
std::optional<ItemRect> item_rect(ShadowPanels& shadow, const char* window, ImGuiID id);
/// The same, the item named `label` at the window's top level.
std::optional<ItemRect> item_rect(ShadowPanels& shadow, const char* window, const char* label);

}  // namespace handrig::ui_test
