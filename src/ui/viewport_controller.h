#pragma once
// The mouse in the 3D view mapped to the camera and to editor commands through the active tool
// (Blender/Maya conventions):
// - middle drag or Alt+left drag: orbit; with Shift: pan; Alt+right drag: dolly; wheel: zoom;
// - left click/drag by tool: Select (click a point, Shift adds, drag a box), Place (click the skin:
//   standard point, Shift constraint, Ctrl inflation), Move (drag the selected points at rest),
//   Pose (drag a joint vertically: its first DOF, Shift its second; or drag one of the selected
//   joint's gizmo rings around it: that DOF, by the angle swept), Move joint (drag a joint's
//   rest centre), Wrinkle (Ctrl+click a wrinkle's point: that wrinkle; then a click puts a point in
//   or out of its line or influenced set, or makes it the axis (two clicks) or inflation point, as
//   EditorState::wrinkle_step says; a box adds to the line or influenced set; with no wrinkle
//   selected, clicks and boxes select points for a new one).
// Edits go through the Workspace (undoable, drags merged); errors propagate to the caller, which
// shows them, and cancel the gesture.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "editor/joint_gizmo.h"
#include "ui/input_frame.h"
#include "ui/workspace.h"

namespace handrig::ui {

class ViewportController {
 public:
  /// Consumes the frame's pointer events. `panels_have_mouse`: the panels own the mouse now, so
  /// a press starts nothing here (drags already started go on).
  void handle(const InputFrame& frame, bool panels_have_mouse, Workspace& workspace);
  /// The corners of the box being dragged with the Select tool, for drawing it.
  std::optional<std::pair<view::Pixel, view::Pixel>> selection_box() const {
    if (gesture_ != Gesture::box) return std::nullopt;
    return std::pair{start_, last_};
  }
  /// A drag that moves the picture is in progress: orbit, pan, dolly, or points, a joint or a
  /// joint centre being dragged.
  /// The camera is being turned, panned or dollied (every pixel changes each frame).
  bool camera_moving() const { return gesture_ == Gesture::orbit || gesture_ == Gesture::pan || gesture_ == Gesture::dolly; }
  bool moving() const {
    return gesture_ == Gesture::orbit || gesture_ == Gesture::pan || gesture_ == Gesture::dolly ||
           gesture_ == Gesture::move_points || gesture_ == Gesture::pose_joint || gesture_ == Gesture::move_joint ||
           gesture_ == Gesture::turn_ring;
  }
  /// The gizmo ring being dragged (its DOF's angle shown), or null.
  const editor::RingDrag* ring_drag() const { return gesture_ == Gesture::turn_ring && ring_drag_ ? &*ring_drag_ : nullptr; }
  /// Ends whatever gesture is in progress without finishing it (after an error, or a dialog).
  void cancel(Workspace& workspace);

 private:
  void handle_event(const InputEvent& event, bool panels_have_mouse, Workspace& workspace);
  /// Dollies by `factor` (< 1: nearer) towards what is under `pixel`.
  void zoom_at(view::Pixel pixel, double factor, Workspace& workspace);
  enum class Gesture { none, orbit, pan, dolly, click, box, move_points, pose_joint, move_joint, turn_ring };

  void press(const InputEvent& event, Workspace& workspace);
  void move(const InputEvent& event, Workspace& workspace);
  void release(const InputEvent& event, Workspace& workspace);
  void click(const InputEvent& event, Workspace& workspace);
  void wrinkle_click(const InputEvent& event, Workspace& workspace);
  void wrinkle_box(view::Pixel corner, Workspace& workspace);
  void start_tool_drag(Workspace& workspace);
  void drag_tool(view::Pixel at, Workspace& workspace);
  std::optional<int> joint_at(const Workspace& workspace, view::Pixel pixel) const;
  /// With the Pose tool and a joint selected: a press on one of its rings starts turning it.
  bool start_ring_drag(Workspace& workspace);

  Gesture gesture_ = Gesture::none;
  MouseButton button_ = MouseButton::left;
  view::Pixel start_, last_;
  Modifiers start_modifiers_;
  std::vector<int> box_base_;  // the selection a Shift-box adds to
  // A drag of points or of a joint centre: rest positions at the start and their motion per pixel
  // right and down (linear in the drag, so targets are relative to the drag's start).
  std::vector<int> ids_;
  std::vector<glm::dvec3> base_, per_dx_, per_dy_;
  std::string joint_;
  int dof_ = 0;
  double start_angle_ = 0;
  std::optional<editor::RingDrag> ring_drag_;
  std::optional<int> axis_first_;  // the Wrinkle tool's first axis point, waiting for the second
};

}  // namespace handrig::ui
