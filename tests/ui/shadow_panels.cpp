#include "shadow_panels.h"

#include <imgui_internal.h>

#include "ui/actions.h"
#include "ui/panels.h"

namespace handrig::ui_test {

ShadowPanels::ShadowPanels(const std::string& rig, int width, int height, bool run_actions)
    : workspace_(ui::Workspace::open(rig)), run_actions_(run_actions) {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = {static_cast<float>(width), static_cast<float>(height)};
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 3, style.FrameRounding = 2, style.WindowBorderSize = 0;
  ImFontConfig font;
  font.SizePixels = 13;
  io.Fonts->AddFontDefault(&font);
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  workspace_.pose_library = std::string(HANDRIG_SOURCE_DIR) + "/assets/poses";  // as `handrig` sets it (the bundled one)
  for (int k = 0; k < 3; ++k) frame({-1, -1}, false);
}

ShadowPanels::~ShadowPanels() { ImGui::DestroyContext(); }

ImGuiID ShadowPanels::frame(ImVec2 at, bool down) {
  ImGuiIO& io = ImGui::GetIO();
  io.DeltaTime = 1.0f / 60;
  io.MousePos = at;
  io.MouseDown[0] = down;
  ImGui::NewFrame();
  ui::Actions actions;
  const float menu = ui::main_menu(workspace_, actions);
  layout_ = ui::layout_panels(io.DisplaySize.x, io.DisplaySize.y, menu, 1, workspace_.panel_sizes);
  const editor::EditorState& state = workspace_.state();
  scratch_.pose_folder = workspace_.pose_library;
  scratch_.worst_motion = workspace_.worst_motion;
  ui::tools_panel(state, layout_.tools, actions);
  ui::outliner_panel(state, layout_.outliner, actions);
  ui::properties_panel(state, layout_.properties, scratch_, actions);
  ui::display_panel(workspace_.display, state, layout_.display, actions);
  const float timeline_height = ImGui::GetFrameHeightWithSpacing() * 4 + ImGui::GetStyle().WindowPadding.y * 2;
  if (workspace_.timeline_shown)
    ui::timeline_panel(workspace_,
                       {layout_.outliner.x + layout_.outliner.width, layout_.status.y - timeline_height,
                        layout_.properties.x - layout_.outliner.x - layout_.outliner.width, timeline_height},
                       scratch_, actions);
  ui::status_bar(workspace_, ui::FrameStats{}, layout_.status);
  ui::dialogs_panel(workspace_, scratch_, actions);
  const ImGuiID hovered = ImGui::GetCurrentContext()->HoveredId;
  ImGui::EndFrame();
  if (run_actions_) actions.run(workspace_);
  return hovered;
}

void ShadowPanels::click(ImVec2 at) {
  frame(at, false);
  frame(at, true);
  frame(at, false);
  frame({-1, -1}, false);
}

std::optional<ImVec2> ShadowPanels::find(const char* window, const char* id) {
  ImGuiWindow* w = ImGui::FindWindowByName(window);
  if (!w) return std::nullopt;
  const ImVec2 from = w->Pos, to{w->Pos.x + w->Size.x, w->Pos.y + w->Size.y};
  const ImGuiID wanted = w->GetID(id);
  for (float y = from.y + 2; y < to.y; y += 3)
    for (float x = from.x + 4; x < to.x; x += 6) {
      if (frame({x, y}, false) != wanted) continue;
      // The item's row and columns under the mouse: its centre from the extent hovered.
      float x1 = x;
      while (x1 + 2 < to.x && frame({x1 + 2, y}, false) == wanted) x1 += 2;
      float y1 = y;
      while (frame({x, y1 + 1}, false) == wanted) y1 += 1;
      frame({-1, -1}, false);
      return ImVec2{(x + x1) / 2, (y + y1) / 2};
    }
  return std::nullopt;
}

}  // namespace handrig::ui_test
