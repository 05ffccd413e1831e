// The Display panel: which layers to draw, the DFFD degree, rest or posed.
#include <imgui.h>

#include <algorithm>

#include "editor/rig_commands.h"
#include "ui/panel_widgets.h"
#include "ui/panels.h"

namespace handrig::ui {
namespace {

/// A checkbox for one display flag; toggling it queues the change.
void toggle(const char* label, bool value, bool DisplaySettings::*flag, Actions& actions) {
  if (ImGui::Checkbox(label, &value)) actions.add([flag, value](Workspace& w) { w.display.*flag = value; });
}

}  // namespace

void display_panel(const DisplaySettings& display, const editor::EditorState& state, const PanelRect& rect, Actions& actions) {
  begin_side_panel("Display", rect, PanelRole::display, actions);
  const struct {
    const char* label;
    bool DisplaySettings::*flag;
  } flags[] = {{"skin", &DisplaySettings::skin},         {"wireframe (W)", &DisplaySettings::wireframe},
                 {"x-ray (X)", &DisplaySettings::xray},     {"points", &DisplaySettings::controls},
                 {"wrinkles", &DisplaySettings::wrinkles}, {"skeleton", &DisplaySettings::skeleton},
                 {"grid", &DisplaySettings::grid},         {"heat map (H)", &DisplaySettings::heat},
                 {"cage", &DisplaySettings::cage},         {"no wrinkle", &DisplaySettings::unassigned},
                 {"texture", &DisplaySettings::texture},
                 {"its wrinkle", &DisplaySettings::only_wrinkle}, {"influence", &DisplaySettings::influence},
                 {"legend", &DisplaySettings::legend}};
  // Two columns when the longest label fits twice, else one: no label cut.
  float longest = 0;
  for (const auto& f : flags) longest = std::max(longest, ImGui::CalcTextSize(f.label).x);
  const float cell = longest + ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::GetStyle().CellPadding.x;
  const int columns = ImGui::GetContentRegionAvail().x >= 2 * cell ? 2 : 1;
  if (ImGui::BeginTable("layers", columns)) {
    for (const auto& f : flags) {
      ImGui::TableNextColumn();
      toggle(f.label, display.*f.flag, f.flag, actions);
    }
    ImGui::EndTable();
  }
  if (display.heat) hint("heat: the first selected point's region of influence");
  if ((display.only_wrinkle || display.influence) && !state.selection.wrinkle)
    hint("only its wrinkle, influence: select a wrinkle (Outliner, or Ctrl+click its point with the Wrinkle tool)");
  else if (display.influence) hint("influence: the skin coloured by how far it moves when the wrinkle's DOF turns");
  ImGui::Separator();
  int degree = state.rig().dffd.degree;
  ImGui::Text("DFFD degree");
  ImGui::SameLine();
  bool picked = ImGui::RadioButton("1", &degree, 1);
  ImGui::SameLine();
  picked |= ImGui::RadioButton("3", &degree, 3);
  if (picked && degree != state.rig().dffd.degree)
    actions.add([degree](Workspace& w) { w.edit(editor::set_degree(degree), EditKind::rest); });
  int rest = display.show_rest ? 1 : 0;
  ImGui::Text("Show");
  ImGui::SameLine();
  bool changed = ImGui::RadioButton("posed", &rest, 0);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("rest", &rest, 1);
  if (changed) actions.add([rest](Workspace& w) { w.display.show_rest = rest == 1; });
  ImGui::End();
}

}  // namespace handrig::ui
