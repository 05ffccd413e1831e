// Morphology (paper §3.3): finger lengths, hand thickness, thumb spread; the values wait in the
// panel until Apply makes them one command that replaces the rest hand (the default hand's
// joints are needed; another rig gets the editor's message in the error modal).
#include <imgui.h>

#include "editor/rig_commands.h"
#include "ui/panel_widgets.h"
#include "ui/panels.h"

namespace handrig::ui {
namespace {

/// The value that leaves the hand as it is: 0 degrees of thumb spread, a factor 1 otherwise.
float neutral(const std::string& name) { return name == "thumb_spread" ? 0.0f : 1.0f; }

}  // namespace

void morphology_section(PanelScratch& scratch, Actions& actions) {
  for (const std::string& name : morph_parameter_names()) {
    if (!scratch.morph.count(name)) scratch.morph[name] = neutral(name);
    const bool degrees = name == "thumb_spread";
    // The name on its own line: beside a slider the panel's width cut "finger_length.index" to
    // "finger_length" for all five fingers.
    ImGui::TextUnformatted(name.c_str());
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::SliderFloat(("##" + name).c_str(), &scratch.morph[name], degrees ? -30.0f : 0.5f, degrees ? 30.0f : 1.5f,
                       degrees ? "%.1f deg" : "x %.2f");
  }
  if (ImGui::Button("Apply")) {
    MorphParameters parameters;
    for (const auto& [name, value] : scratch.morph)
      if (value != neutral(name)) parameters[name] = value;
    actions.add([parameters](Workspace& w) { w.morph(parameters); });
  }
  ImGui::SameLine();
  if (ImGui::Button("Reset sliders")) scratch.morph.clear();
  hint("Apply makes a new rest hand (one undo step); it is written beside the rig when saved.");
}

}  // namespace handrig::ui
