#include "editor/open_hand_checks.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "rig/hand_checks.h"

namespace handrig::editor {

bool is_imported_mesh_file(const std::string& mesh_file) {
  std::string ext = std::filesystem::path(mesh_file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".glb" || ext == ".gltf" || ext == ".fbx" || ext == ".dae";
}

OpenFindings open_hand_checks(const RigDocument& document) {
  OpenFindings out;
  if (!is_imported_mesh_file(document.mesh_file)) return out;
  for (const HandFindings& f : {check_hand_skeleton(document.rig.skeleton, document.rig.left),
                                check_hand_skin(document.mesh, document.rig.skeleton)}) {
    out.errors.insert(out.errors.end(), f.errors.begin(), f.errors.end());
    out.notes.insert(out.notes.end(), f.notes.begin(), f.notes.end());
  }
  return out;
}

std::string open_status(const std::string& path, const OpenFindings& findings) {
  std::string s = "opened " + path;
  for (const std::string& line : findings.errors.empty() ? findings.notes : findings.errors) s += "; " + line;
  return s;
}

}  // namespace handrig::editor
