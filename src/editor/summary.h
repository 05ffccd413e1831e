#pragma once
// The editor's state as a few lines of text (`print summary` in scripts).
#include <string>

#include "editor/editor.h"

namespace handrig::editor {

/// One line each: the rig file (and whether it has unsaved changes), the mesh, the DFFD
/// settings, the control points by kind, the joints, the wrinkles, the pose, the selection, the
/// undo history. Ends with a newline.
std::string summary_text(const Editor& editor);

/// The selected point ids, wrinkle and joint, e.g. "points 3 7 9; wrinkle pip; joint none".
std::string selection_text(const Selection& selection);

}  // namespace handrig::editor
