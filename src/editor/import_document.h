#pragma once
// File > Import: a hand mesh file (glTF, FBX, OBJ, ...) made into a new rig document — rigged from
// the file's own skeleton when it has one, else from the default skeleton fitted to it
// (exchange/hand_import.h), with the file's units, up axis and side recorded in the rig.
#include <string>
#include <vector>

#include "editor/rig_document.h"

namespace handrig::editor {

struct ImportedDocument {
  RigDocument document;            ///< path "" (not saved yet), mesh_file the absolute mesh path
  std::string skeleton_from;       ///< where the skeleton came from, for the status line
  std::vector<std::string> notes;  ///< what the import noticed (mesh taken, welded seams, open skin)
};

/// Reads and rigs `path`. Pure (a worker thread may call it). Throws InputError naming the file and
/// the element or joint on bad input.
ImportedDocument imported_document(const std::string& path);

}  // namespace handrig::editor
