// The menu bar: File, Edit, View, Help.
#include <imgui.h>

#include "ui/panels.h"

namespace handrig::ui {
namespace {

void file_menu(const Workspace& workspace, Actions& actions) {
  if (!ImGui::BeginMenu("File")) return;
  if (ImGui::MenuItem("Open rig...", "Ctrl+O")) actions.add([](Workspace& w) { w.show_file_dialog(FilePurpose::open_rig); });
  if (ImGui::BeginMenu("Open recent", !workspace.settings.recent.empty())) {
    for (const std::string& path : workspace.settings.recent)
      if (ImGui::MenuItem(path.c_str())) actions.add([path](Workspace& w) { w.open_rig(path); });
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Import mesh into a new rig...", "Ctrl+I"))
    actions.add([](Workspace& w) { w.show_file_dialog(FilePurpose::import_mesh); });
  ImGui::Separator();
  if (ImGui::MenuItem("Save", "Ctrl+S")) actions.add([](Workspace& w) { w.save(); });
  if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) actions.add([](Workspace& w) { w.show_file_dialog(FilePurpose::save_rig_as); });
  ImGui::Separator();
  if (ImGui::MenuItem("Load pose...")) actions.add([](Workspace& w) { w.show_file_dialog(FilePurpose::load_pose); });
  if (ImGui::MenuItem("Save pose...")) actions.add([](Workspace& w) { w.show_file_dialog(FilePurpose::save_pose); });
  if (ImGui::MenuItem("Export posed mesh (OBJ)..."))
    actions.add([](Workspace& w) { w.show_file_dialog(FilePurpose::export_posed_obj); });
  if (ImGui::MenuItem("Export for engines (glTF: LBS + correctives)..."))
    actions.add([](Workspace& w) { w.show_file_dialog(FilePurpose::export_gltf); });
  if (ImGui::MenuItem("Screenshot...", nullptr)) actions.add([](Workspace& w) { w.show_file_dialog(FilePurpose::screenshot); });
  if (ImGui::MenuItem("Quick screenshot", "F12")) actions.add([](Workspace& w) { w.request_screenshot(w.next_screenshot_path()); });
  ImGui::Separator();
  if (ImGui::MenuItem("Quit", "Ctrl+Q")) actions.add([](Workspace& w) { w.request_quit(); });
  ImGui::EndMenu();
}

void edit_menu(const Workspace& workspace, Actions& actions) {
  if (!ImGui::BeginMenu("Edit")) return;
  const editor::Editor& editor = workspace.editor();
  const std::string undo = editor.can_undo() ? "Undo " + editor.undo_name() : "Undo";
  const std::string redo = editor.can_redo() ? "Redo " + editor.redo_name() : "Redo";
  if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, editor.can_undo())) actions.add([](Workspace& w) { w.undo(); });
  if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z / Ctrl+Y", false, editor.can_redo())) actions.add([](Workspace& w) { w.redo(); });
  ImGui::Separator();
  if (ImGui::MenuItem("Auto-rig the mesh")) actions.add([](Workspace& w) { w.autorig(); });
  ImGui::Separator();
  if (ImGui::MenuItem("Clear selection", "Esc")) actions.add([](Workspace& w) { w.editor().clear_selection(); });
  ImGui::EndMenu();
}

void view_menu(bool orthographic, Actions& actions) {
  if (!ImGui::BeginMenu("View")) return;
  const struct {
    const char* label;
    const char* key;
    view::NamedView view;
  } views[] = {{"Front (down the fingers)", "1", view::NamedView::front},
               {"Back", "2", view::NamedView::back},
               {"Palm", "3", view::NamedView::palm},
               {"Side (thumb)", "4", view::NamedView::side},
               {"Three-quarter", "5", view::NamedView::three_quarter}};
  for (const auto& v : views)
    if (ImGui::MenuItem(v.label, v.key)) actions.add([named = v.view](Workspace& w) { w.set_view(named); });
  ImGui::Separator();
  if (ImGui::MenuItem("Orthographic", "Shift+5", orthographic)) actions.add([](Workspace& w) { w.toggle_orthographic(); });
  if (ImGui::MenuItem("Reset panel sizes")) actions.add([](Workspace& w) { w.panel_sizes = {}; });
  if (ImGui::MenuItem("Frame all", "Home")) actions.add([](Workspace& w) { w.frame_all(); });
  if (ImGui::MenuItem("Frame selection", "F")) actions.add([](Workspace& w) { w.frame_selected(); });
  if (ImGui::MenuItem("Timeline", "T")) actions.add([](Workspace& w) { w.timeline_shown = !w.timeline_shown; });
  ImGui::EndMenu();
}

void help_menu(Actions& actions) {
  if (!ImGui::BeginMenu("Help")) return;
  if (ImGui::MenuItem("Keys and mouse")) actions.add([](Workspace& w) { w.dialogs.help = true; });
  ImGui::EndMenu();
}

}  // namespace

float main_menu(const Workspace& workspace, Actions& actions) {
  if (!ImGui::BeginMainMenuBar()) return 0;
  file_menu(workspace, actions);
  edit_menu(workspace, actions);
  view_menu(workspace.state().view.camera.orthographic, actions);
  help_menu(actions);
  const float height = ImGui::GetWindowSize().y;
  ImGui::EndMainMenuBar();
  return height;
}

}  // namespace handrig::ui
