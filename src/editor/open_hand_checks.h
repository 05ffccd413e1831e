#pragma once
// File > Open of a rig whose mesh is a glTF or FBX file (a hand brought in from elsewhere): the
// hand checks the auto-rig runs on such a hand (rig/hand_checks.h) run on the opened rig, so a flex
// axis bent backwards, a DOF name posing cannot address, a joint outside the skin, a missing joint
// or an open or unwelded skin is said at once, as a note in the status line (never a modal).
#include <string>
#include <vector>

#include "editor/rig_document.h"

namespace handrig::editor {

struct OpenFindings {
  std::vector<std::string> errors;  ///< each names the joint or the mesh
  std::vector<std::string> notes;
};

/// Whether `mesh_file` is one the checks are for: .glb, .gltf, .fbx, .dae (any case).
bool is_imported_mesh_file(const std::string& mesh_file);

/// check_hand_skeleton (with the rig's side) and check_hand_skin on `document`'s rig and rest mesh
/// when its mesh file is an imported one (is_imported_mesh_file); nothing otherwise. Pure.
OpenFindings open_hand_checks(const RigDocument& document);

/// One status line: "opened PATH", then the errors (when any) or the notes, joined by "; ".
std::string open_status(const std::string& path, const OpenFindings& findings);

}  // namespace handrig::editor
