#pragma once
// What the window shows, reduced to a value that changes whenever the picture must: the status
// line, which dialogs are open, the posed skin, the selection, the camera, whether long work runs.
// The window compares it before and after each pass (input, a finished worker, an action): a
// change draws a few more frames, so that a dialog opened by an action or closed by a worker
// appears at once and not at the next mouse move, while an unchanged window waits for events.
#include <cstdint>
#include <string>

#include "editor/selection.h"
#include "ui/workspace.h"

namespace handrig::ui {

struct RedrawStamp {
  std::string status;
  bool status_is_error = false;
  unsigned dialogs = 0;  ///< one bit per dialog: error, file, unsaved, recovery, help, working
  std::uint64_t skin_version = 0;
  std::uint64_t topology_version = 0;
  editor::Selection selection;
  double yaw = 0, pitch = 0, distance = 0, target_x = 0, target_y = 0, target_z = 0;
  bool busy = false;
  friend bool operator==(const RedrawStamp&, const RedrawStamp&) = default;
};

RedrawStamp redraw_stamp(const Workspace& workspace);

}  // namespace handrig::ui
