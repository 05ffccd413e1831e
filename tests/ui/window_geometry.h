#pragma once
// Where the editor window shows things, computed with the editor's own code (the workspace
// framed as the window frames it: the panels' free middle at the window's size), so a test can
// click on a joint or on the skin without reading pixels.
#include <string>

#include "ui/workspace.h"

namespace handrig::ui_test {

class WindowGeometry {
 public:
  /// The rig as a `width` x `height` window shows it from `view` (after the view's number key).
  WindowGeometry(const std::string& rig, int width, int height, view::NamedView view);

  /// The window pixel of a world point, rounded.
  struct Point {
    int x, y;
  };
  Point of(const glm::dvec3& world) const;
  /// The posed centre of joint `name`.
  Point joint(const std::string& name) const;
  /// On the finger rig: the skin point facing the camera (largest z) halfway up the proximal
  /// segment (between mcp and pip).
  Point finger_skin_between_joints() const;
  const ui::Workspace& workspace() const { return workspace_; }

 private:
  ui::Workspace workspace_;
};

}  // namespace handrig::ui_test
