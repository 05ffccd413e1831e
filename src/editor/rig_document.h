#pragma once
// What the editor edits and saves: a rig, its rest mesh, and where they live on disk.
#include <memory>
#include <string>

#include "mesh/mesh.h"
#include "mesh/mesh_file.h"
#include "rig/rig.h"

namespace handrig::editor {

struct RigDocument {
  std::string path;       ///< the rig file it was opened from or last saved to; "" for none yet
  /// The skin's mesh file, resolved (what the rig's `mesh.path` points to); "" when the mesh exists
  /// only in memory (a generated or morphed hand): saving the rig then writes it beside the rig.
  std::string mesh_file;
  Rig rig;
  Mesh mesh;  ///< the rest mesh
  /// The mesh file's base-colour texture, read with the mesh; null when it has none.
  std::shared_ptr<const MeshFileInfo::Image> base_colour;
};

}  // namespace handrig::editor
