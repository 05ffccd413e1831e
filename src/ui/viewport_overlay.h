#pragma once
// What the window draws over the 3D view with Dear ImGui, in window pixels from the editor's own
// camera: the Pose tool's gizmo rings on the selected joint (one per DOF, its allowed range
// thicker, its current angle marked, the dragged one highlighted with its angle by the cursor);
// a dark ring around each selected control point (the gold highlight alone is lost on amber
// points) and a light ring around the selected wrinkle's influenced set (influence display),
// both only on points the posed skin does not hide unless x-ray; the legend of the colours.
// Includes ImGui: the ui layer only.
#include "ui/panel_layout.h"
#include "ui/viewport_controller.h"
#include "ui/workspace.h"

namespace handrig::ui {

/// The gizmo of the selected joint, when the Pose tool is on and the posed skin is shown.
void draw_joint_gizmo(const Workspace& workspace, const ViewportController& viewport);

/// The rings around selected points and, with Display > influence, the selected wrinkle's
/// influenced points. `moving`: the picture is being dragged, so points are not tested for being
/// hidden (that needs the skin's ray tree rebuilt for each new skin).
void draw_point_rings(const Workspace& workspace, bool moving);

/// The colour key in the lower left corner of `view` (the 3D view's free area, ImGui units),
/// when Display > legend is on.
void draw_legend(const Workspace& workspace, const PanelRect& view);

}  // namespace handrig::ui
