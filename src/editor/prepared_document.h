#pragma once
// A document checked and frozen ahead of time: the slow part of opening a rig or replacing it
// (auto-rig, morphology, an imported mesh), which the window runs on a worker thread while it keeps
// drawing. Preparing touches nothing but its own document, so any thread may do it.
#include "editor/live_deformer.h"
#include "editor/rig_document.h"

namespace handrig::editor {

struct PreparedDocument {
  RigDocument document;
  LiveDeformer deformer;  ///< document.rig frozen over document.mesh at rest
};

/// Checks `document`'s rig against its mesh (check_rig_mesh: indices, constraint points on their
/// vertices) and freezes it on `threads` threads (0: all cores). Throws InputError, naming the
/// document's path (or "rig"), for a rig DFFD cannot use.
PreparedDocument prepare_document(RigDocument document, int threads = 0);

}  // namespace handrig::editor
