// The status bar: mesh and rig sizes, the last edit's times, frame time, the last message.
#include <imgui.h>

#include <cstdio>
#include <string>

#include "ui/panels.h"

namespace handrig::ui {
namespace {

std::string milliseconds(const std::optional<double>& ms) {
  if (!ms) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f ms", *ms);
  return text;
}

}  // namespace

void status_bar(const Workspace& workspace, const FrameStats& stats, const PanelRect& rect) {
  ImGui::SetNextWindowPos({rect.x, rect.y});
  ImGui::SetNextWindowSize({rect.width, rect.height});
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {8, 4});
  ImGui::Begin("##status", nullptr, flags);
  const editor::EditorState& state = workspace.state();
  ImGui::Text("%zu vertices | %zu control points | freeze %s | deform %s | frame %.1f ms, %.0f fps |", state.mesh().vertex_count(),
              state.rig().points.size(), milliseconds(workspace.timings.freeze_ms).c_str(),
              milliseconds(workspace.timings.deform_ms).c_str(), stats.frame_ms, stats.fps);
  ImGui::SameLine();
  if (workspace.status_is_error()) ImGui::TextColored({1.0f, 0.45f, 0.4f, 1.0f}, "%s", workspace.status().c_str());
  else ImGui::TextUnformatted(workspace.status().c_str());
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace handrig::ui
