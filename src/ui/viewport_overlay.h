#pragma once
// What the window draws over the 3D view with Dear ImGui, in window pixels from the editor's own
// camera: the Pose tool's gizmo rings on the selected joint (one per DOF, its allowed range
// thicker, its current angle marked, the dragged one highlighted with its angle by the cursor).
// Includes ImGui: the ui layer only.
#include "ui/viewport_controller.h"
#include "ui/workspace.h"

namespace handrig::ui {

/// The gizmo of the selected joint, when the Pose tool is on and the posed skin is shown.
void draw_joint_gizmo(const Workspace& workspace, const ViewportController& viewport);

}  // namespace handrig::ui
