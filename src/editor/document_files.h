#pragma once
// The editor's files: opening a rig (and recovering its autosave), saving it where the user says
// with its mesh path rewritten for the new folder, and the autosave file beside it.
#include <optional>
#include <string>

#include "editor/rig_document.h"
#include "mesh/atomic_file.h"

namespace handrig::editor {

/// Where the autosave of the rig file `rig_path` goes: NAME.autosave.json for NAME.json
/// (`hand.rig.json` -> `hand.rig.autosave.json`), PATH.autosave.json for other names.
std::string autosave_path(const std::string& rig_path);

/// The autosave of `rig_path` when it exists and was written after the rig file (or the rig file
/// is gone): opening `rig_path` should offer to recover it.
std::optional<std::string> newer_autosave(const std::string& rig_path);

/// Loads a rig file and its mesh (load_rig: every check, errors name the file and JSON pointer).
RigDocument open_document(const std::string& path);
/// Loads the autosave of `path` as the document `path` (saving writes `path`, not the autosave).
RigDocument recover_document(const std::string& path);

/// Where a written rig's mesh is.
struct WrittenMesh {
  std::string mesh_file;  ///< the mesh file
  std::string mesh_path;  ///< as the rig file names it: relative to the rig's folder when possible
};

/// Writes `document`'s rig to `path` atomically — keeping the previous file as PATH.bak when
/// `backup` — with its mesh path relative to `path`'s folder. A mesh that exists only in memory
/// (`mesh_file` empty) is written first beside the rig, as NAME.obj for NAME.rig.json or
/// NAME.json. Throws InputError naming the file and the step that failed.
WrittenMesh write_document(const RigDocument& document, const std::string& path, bool backup, SaveIo& io = SaveIo::system());

}  // namespace handrig::editor
