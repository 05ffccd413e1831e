#include "ui/redraw_stamp.h"

namespace handrig::ui {

RedrawStamp redraw_stamp(const Workspace& workspace) {
  const Dialogs& d = workspace.dialogs;
  const editor::EditorState& state = workspace.state();
  const view::Camera& camera = state.view.camera;
  RedrawStamp stamp;
  stamp.status = workspace.status();
  stamp.status_is_error = workspace.status_is_error();
  stamp.dialogs = (d.error ? 1u : 0u) | (d.file ? 2u : 0u) | (d.unsaved ? 4u : 0u) | (d.recovery ? 8u : 0u) | (d.help ? 16u : 0u) |
                  (d.working ? 32u : 0u);
  stamp.skin_version = state.skin_version();
  stamp.topology_version = state.topology_version();
  stamp.selection = state.selection;
  stamp.yaw = camera.yaw_deg, stamp.pitch = camera.pitch_deg, stamp.distance = camera.distance;
  stamp.target_x = camera.target.x, stamp.target_y = camera.target.y, stamp.target_z = camera.target.z;
  stamp.busy = workspace.work().busy();
  return stamp;
}

}  // namespace handrig::ui
