#pragma once
// What a wrinkle moves: per skin vertex, how far it goes when the wrinkle's DOF turns by a test
// angle from the current pose (the influence display's heat map). One deform of the skin: call it
// when the wrinkle, the rig or the pose changes, not every frame.
#include <string>
#include <vector>

#include "editor/editor_state.h"

namespace handrig::editor {

/// The test angle (degrees) by which a wrinkle's DOF turns for wrinkle_motion.
inline constexpr double kInfluenceTestDegrees = 20;

/// Per vertex (V entries, mesh units), the distance the posed skin moves when wrinkle `wrinkle`'s
/// DOF (its `dof`, else its joint's first) turns by `test_degrees` from the state's angle — the
/// other way when that would pass the DOF's upper limit. Throws InputError for an unknown wrinkle.
std::vector<double> wrinkle_motion(const EditorState& state, const std::string& wrinkle, double test_degrees = kInfluenceTestDegrees);

}  // namespace handrig::editor
