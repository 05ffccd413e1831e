#include "editor/document_files.h"

#include <filesystem>
#include <system_error>

#include "dffd/error.h"
#include "mesh/mesh_io.h"
#include "rig/rig_file.h"

namespace handrig::editor {
namespace {

namespace fs = std::filesystem;

std::string without_suffix(const std::string& path, const std::string& suffix) {
  return path.ends_with(suffix) ? path.substr(0, path.size() - suffix.size()) : path;
}

/// `target` as seen from the folder `from`: relative when both are on one root, else absolute.
std::string path_from(const fs::path& folder, const std::string& target) {
  const fs::path absolute = fs::absolute(target).lexically_normal();
  const fs::path relative = absolute.lexically_relative(fs::absolute(folder).lexically_normal());
  return relative.empty() ? absolute.string() : relative.string();
}

}  // namespace

std::string autosave_path(const std::string& rig_path) {
  return (rig_path.ends_with(".json") ? without_suffix(rig_path, ".json") : rig_path) + ".autosave.json";
}

std::optional<std::string> newer_autosave(const std::string& rig_path) {
  const std::string autosave = autosave_path(rig_path);
  std::error_code error;
  const fs::file_time_type saved = fs::last_write_time(autosave, error);
  if (error) return std::nullopt;
  const fs::file_time_type rig = fs::last_write_time(rig_path, error);
  if (error || saved > rig) return autosave;
  return std::nullopt;
}

RigDocument open_document(const std::string& path) {
  LoadedRig loaded = load_rig(path);
  return {loaded.path, loaded.mesh_file, std::move(loaded.rig), std::move(loaded.mesh), std::move(loaded.base_colour)};
}

RigDocument recover_document(const std::string& path) {
  RigDocument document = open_document(autosave_path(path));
  document.path = path;
  return document;
}

WrittenMesh write_document(const RigDocument& document, const std::string& path, bool backup, SaveIo& io) {
  const fs::path folder = fs::path(path).parent_path();
  WrittenMesh written{document.mesh_file, {}};
  if (written.mesh_file.empty()) {
    written.mesh_file = without_suffix(without_suffix(path, ".json"), ".rig") + ".obj";
    write_mesh(written.mesh_file, document.mesh);
  }
  written.mesh_path = path_from(folder.empty() ? fs::path(".") : folder, written.mesh_file);
  Rig rig = document.rig;
  rig.mesh_path = written.mesh_path;
  if (backup)
    save_rig(path, rig, io);
  else
    write_atomically(path, text_to_save(path, [&] { return rig_text(rig); }), io);
  return written;
}

}  // namespace handrig::editor
