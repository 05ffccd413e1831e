#include "editor/prepared_document.h"

#include <utility>

#include "rig/rig_file.h"

namespace handrig::editor {

PreparedDocument prepare_document(RigDocument document, int threads) {
  check_rig_mesh(document.rig, document.mesh, document.path.empty() ? "rig" : document.path);
  LiveDeformer deformer(document.rig, document.mesh.positions, threads);
  return {std::move(document), std::move(deformer)};
}

}  // namespace handrig::editor
