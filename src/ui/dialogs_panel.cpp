// The modals (an error, unsaved changes, a newer autosave, the file dialog, long work's progress)
// and the keys window.
// Each is open exactly while the workspace's dialog state says so.
#include <imgui.h>

#include <filesystem>
#include <functional>

#include "ui/hotkeys.h"
#include "ui/panels.h"

namespace handrig::ui {
namespace {

/// A modal popup `title` open while `open`; `body` draws its contents.
void modal(const char* title, bool open, const std::function<void()>& body) {
  if (open && !ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  const ImVec2 centre = ImGui::GetMainViewport()->GetCenter();
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, {0.5f, 0.5f});
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  if (open) body();
  else ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

std::string file_name(const std::string& path) {
  return path.empty() ? "the rig" : std::filesystem::path(path).filename().string();
}

void help_window(Actions& actions) {
  ImGui::SetNextWindowSize({ImGui::GetFontSize() * 34, ImGui::GetFontSize() * 38}, ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, {0.5f, 0.5f});
  bool open = true;
  if (ImGui::Begin("Keys and mouse", &open)) {
    ImGui::TextUnformatted("Mouse in the 3D view:");
    const char* mouse[][2] = {{"middle drag, Alt+left drag", "orbit"},
                              {"Shift+middle, Alt+Shift+left", "pan"},
                              {"wheel, Alt+right drag", "zoom (the wheel towards the cursor)"},
                              {"left", "the tool (Select, Place, Move, Pose, Joint, Wrinkle)"},
                              {"Pose: drag a ring", "turns that DOF of the selected joint"}};
    if (ImGui::BeginTable("mouse", 2, ImGuiTableFlags_RowBg)) {
      ImGui::TableSetupColumn("mouse", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFontSize() * 14);
      ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthStretch);
      for (const auto& row : mouse) {
        ImGui::TableNextColumn();
        ImGui::TextWrapped("%s", row[0]);
        ImGui::TableNextColumn();
        ImGui::TextWrapped("%s", row[1]);
      }
      ImGui::EndTable();
    }
    ImGui::Spacing();
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
      ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFontSize() * 9);
      ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthStretch);
      for (const Hotkey& h : hotkeys()) {
        ImGui::TableNextColumn();
        ImGui::TextWrapped("%s", h.keys);
        ImGui::TableNextColumn();
        ImGui::TextWrapped("%s", h.what);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
  if (!open) actions.add([](Workspace& w) { w.dialogs.help = false; });
}

}  // namespace

void dialogs_panel(const Workspace& workspace, PanelScratch& scratch, Actions& actions) {
  modal("Working", workspace.dialogs.working, [&] {
    const WorkProgress::Snapshot progress = workspace.work().progress();
    ImGui::TextUnformatted(workspace.work().title().c_str());
    ImGui::ProgressBar(static_cast<float>(progress.fraction), {ImGui::GetFontSize() * 26, 0});
    ImGui::Text("%s (%.1f s)", progress.stage.c_str(), workspace.work().seconds());
  });
  const Dialogs& d = workspace.dialogs;
  modal("Error", d.error.has_value(), [&] {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 36);
    ImGui::TextUnformatted(d.error->c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK", {120, 0})) actions.add([](Workspace& w) { w.dialogs.error.reset(); });
  });
  modal("Unsaved changes", d.unsaved.has_value(), [&] {
    ImGui::Text("%s has unsaved changes. Save them before %s?", file_name(workspace.state().document().path).c_str(),
                d.unsaved->what.c_str());
    if (ImGui::Button("Save (S)")) actions.add([](Workspace& w) { w.answer_unsaved(UnsavedAnswer::save); });
    ImGui::SameLine();
    if (ImGui::Button("Don't save (D)")) actions.add([](Workspace& w) { w.answer_unsaved(UnsavedAnswer::discard); });
    ImGui::SameLine();
    if (ImGui::Button("Cancel (Esc)")) actions.add([](Workspace& w) { w.answer_unsaved(UnsavedAnswer::cancel); });
  });
  modal("Recover autosave", d.recovery.has_value(), [&] {
    ImGui::Text("%s is newer than %s.", file_name(d.recovery->autosave_path).c_str(), file_name(d.recovery->rig_path).c_str());
    ImGui::Text("Recover the autosaved changes (they stay unsaved until you save)?");
    if (ImGui::Button("Recover (R)")) actions.add([](Workspace& w) { w.recover(); });
    ImGui::SameLine();
    if (ImGui::Button("Keep the file (K)")) actions.add([](Workspace& w) { w.decline_recovery(); });
  });
  modal("Are you sure?", d.confirm.has_value(), [&] {
    ImGui::TextUnformatted(d.confirm->question.c_str());
    if (ImGui::Button((d.confirm->yes + " (Enter)").c_str())) actions.add([](Workspace& w) { w.answer_confirmation(true); });
    ImGui::SameLine();
    if (ImGui::Button("Cancel (Esc)")) actions.add([](Workspace& w) { w.answer_confirmation(false); });
  });
  modal("Choose a file", d.file.has_value(), [&] { file_dialog(*d.file, d.gltf_export, scratch, actions); });
  if (d.help) help_window(actions);
}

}  // namespace handrig::ui
