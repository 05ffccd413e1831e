#pragma once
// What the panels keep between frames that is neither editor state nor a display setting: a value
// being dragged or typed before it becomes one command, the fields of the new-wrinkle form.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "editor/pose_library.h"
#include "editor/range_of_motion.h"

namespace handrig::ui {

struct PanelScratch {
  /// The widget whose value is being edited (an ImGuiID, 0 for none) and its value so far.
  unsigned active_widget = 0;
  std::array<float, 4> active_value{};
  /// The new-wrinkle form.
  std::string wrinkle_name;
  int wrinkle_joint = 0;  ///< index into the skeleton
  int wrinkle_dof = 0;    ///< 0: all DOFs, k: DOF k - 1
  /// The file dialog's name field.
  std::string file_name;
  /// The morphology sliders' values, by parameter name, until applied.
  std::map<std::string, float> morph;
  /// The Pose section: the library's folder (the window copies Workspace::pose_library here),
  /// its poses as last listed, the blend weight, the digits of "copy digit".
  std::string pose_folder;
  std::string listed_folder;
  std::vector<editor::LibraryPose> library;
  float pose_blend = 1.0f;
  int copy_from = 0, copy_to = 1;
  /// The timeline: the key time whose diamond is being dragged.
  std::optional<double> dragged_key;
  /// The range-of-motion check's worst steps (the window copies Workspace::worst_motion here).
  std::vector<editor::MotionStep> worst_motion;
};

/// Frame timing for the status bar.
struct FrameStats {
  double frame_ms = 0;  ///< building and drawing the last frame (UI, scene, GL)
  double fps = 0;       ///< frames drawn in the last second (the window draws only when needed)
};

}  // namespace handrig::ui
