// The file dialog: the folder's sub-folders and the files the purpose can use, a name field;
// clicking a folder enters it, clicking a file takes its name, double-clicking chooses it.
#include <imgui.h>

#include <cctype>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "mesh/mesh_io.h"
#include "ui/panels.h"

namespace handrig::ui {
namespace {
namespace fs = std::filesystem;

const char* purpose_title(FilePurpose purpose) {
  switch (purpose) {
    case FilePurpose::open_rig: return "Open a rig (.json)";
    case FilePurpose::import_mesh: return "Import a hand mesh into a new rig (.glb, .gltf, .fbx, .dae, .obj, .ply, .off, .stl)";
    case FilePurpose::save_rig_as: return "Save the rig as (.json)";
    case FilePurpose::export_posed_obj: return "Export the posed skin (.obj)";
    case FilePurpose::export_gltf: return "Export the rig for engines: glTF 2.0 with LBS weights and correctives (.glb, .gltf)";
    case FilePurpose::screenshot: return "Save a screenshot of the window (.png)";
    case FilePurpose::load_pose: return "Load a pose (.json)";
    case FilePurpose::save_pose: return "Save the pose (.json)";
  }
  return "";
}

bool listed(FilePurpose purpose, const fs::path& file) {
  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  switch (purpose) {
    case FilePurpose::open_rig:
    case FilePurpose::save_rig_as:
    case FilePurpose::load_pose:
    case FilePurpose::save_pose: return ext == ".json" && file.string().find(".autosave.") == std::string::npos;
    case FilePurpose::import_mesh: {
      const std::vector<std::string> known = mesh_extensions();
      return std::find(known.begin(), known.end(), ext) != known.end();
    }
    case FilePurpose::export_posed_obj: return ext == ".obj";
    case FilePurpose::export_gltf: return ext == ".glb" || ext == ".gltf";
    case FilePurpose::screenshot: return ext == ".png";
  }
  return false;
}

struct Entries {
  std::vector<std::string> folders, files;
};

Entries entries_of(const FileDialog& dialog) {
  Entries entries;
  std::error_code error;
  for (const fs::directory_entry& e : fs::directory_iterator(dialog.folder, fs::directory_options::skip_permission_denied, error)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with(".")) continue;
    if (e.is_directory(error)) entries.folders.push_back(name);
    else if (listed(dialog.purpose, e.path())) entries.files.push_back(name);
  }
  std::sort(entries.folders.begin(), entries.folders.end());
  std::sort(entries.files.begin(), entries.files.end());
  return entries;
}

Action enter_folder(std::string folder) {
  return [folder](Workspace& w) {
    if (w.dialogs.file) w.dialogs.file->folder = fs::weakly_canonical(folder).string();
  };
}

Action choose(const std::string& folder, const std::string& name) {
  const fs::path path = fs::path(name).is_absolute() ? fs::path(name) : fs::path(folder) / name;
  return [path](Workspace& w) { w.choose_file(path.string()); };
}

/// The glTF export's options, as handrig export's.
void gltf_options(const GltfExportSettings& settings, Actions& actions) {
  ImGui::TextUnformatted("joints a vertex");
  for (const int n : {4, 8}) {
    ImGui::SameLine();
    if (ImGui::RadioButton(n == 4 ? "4" : "8", settings.influences == n))
      actions.add([n](Workspace& w) { w.dialogs.gltf_export.influences = n; });
  }
  int correctives = settings.correctives;
  if (ImGui::InputInt("corrective morph targets", &correctives))
    actions.add([n = std::clamp(correctives, 0, 1000)](Workspace& w) { w.dialogs.gltf_export.correctives = n; });
  ImGui::TextUnformatted("units");
  ImGui::SameLine();
  if (ImGui::RadioButton("m (glTF)", settings.metres)) actions.add([](Workspace& w) { w.dialogs.gltf_export.metres = true; });
  ImGui::SameLine();
  if (ImGui::RadioButton("cm (the rig's)", !settings.metres)) actions.add([](Workspace& w) { w.dialogs.gltf_export.metres = false; });
}

}  // namespace

void file_dialog(const FileDialog& dialog, const GltfExportSettings& settings, PanelScratch& scratch, Actions& actions) {
  if (ImGui::IsWindowAppearing()) scratch.file_name = dialog.name;
  ImGui::TextUnformatted(purpose_title(dialog.purpose));
  ImGui::TextDisabled("%s", dialog.folder.c_str());
  const Entries entries = entries_of(dialog);
  if (ImGui::BeginListBox("##entries", {ImGui::GetFontSize() * 32, ImGui::GetFontSize() * 16})) {
    if (ImGui::Selectable("../")) actions.add(enter_folder((fs::path(dialog.folder) / "..").string()));
    for (const std::string& folder : entries.folders)
      if (ImGui::Selectable((folder + "/").c_str())) actions.add(enter_folder((fs::path(dialog.folder) / folder).string()));
    for (const std::string& file : entries.files) {
      if (ImGui::Selectable(file.c_str(), scratch.file_name == file, ImGuiSelectableFlags_AllowDoubleClick)) {
        scratch.file_name = file;
        if (ImGui::IsMouseDoubleClicked(0)) actions.add(choose(dialog.folder, file));
      }
    }
    ImGui::EndListBox();
  }
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  // One field per purpose: ImGui keeps a field's edit state by its ID, and the last dialog's text
  // would otherwise come back instead of this one's proposed name.
  ImGui::PushID(static_cast<int>(dialog.purpose));
  const bool entered = ImGui::InputText("name", &scratch.file_name, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::PopID();
  if (dialog.purpose == FilePurpose::export_gltf) gltf_options(settings, actions);
  const bool opens = dialog.purpose == FilePurpose::open_rig || dialog.purpose == FilePurpose::import_mesh ||
                     dialog.purpose == FilePurpose::load_pose;
  if (ImGui::Button(opens ? "Open" : "Save", {120, 0}) || entered || dialog.confirmed)
    actions.add(choose(dialog.folder, scratch.file_name));
  ImGui::SameLine();
  if (ImGui::Button("Cancel", {120, 0})) actions.add([](Workspace& w) { w.dialogs.file.reset(); });
}

}  // namespace handrig::ui
