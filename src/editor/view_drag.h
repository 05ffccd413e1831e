#pragma once
// Drags in the viewport turned into edits at rest: a drag of (dx, dy) pixels moves a point in the
// view plane at its depth; a point the pose has moved gets that motion mapped back to rest
// through the rotation posing gives it, so it follows the cursor on the posed skin.
#include <utility>
#include <vector>

#include "editor/editor_state.h"

namespace handrig::editor {

/// The world displacement parallel to the image plane, at the depth of `at`, whose projection
/// is (dx, dy) pixels (x right, y down). Zero for a point behind the eye.
glm::dvec3 view_plane_offset(const view::Camera& camera, const view::Viewport& viewport, const glm::dvec3& at, double dx, double dy);

/// New rest positions of the points `ids` dragged by (dx, dy) pixels in the state's view: all at
/// the depth of their posed centroid, so they move together. Throws InputError for an unknown id.
std::vector<std::pair<int, glm::dvec3>> dragged_points(const EditorState& state, const std::vector<int>& ids, double dx, double dy);

/// The new rest centre of joint `joint` (index) dragged by (dx, dy) pixels: its posed centre moves
/// in the view plane, mapped back through its parent's pose.
glm::dvec3 dragged_joint_center(const EditorState& state, int joint, double dx, double dy);

}  // namespace handrig::editor
