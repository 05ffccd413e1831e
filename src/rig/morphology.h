#pragma once
// Morphology (paper §3.3): parameterised edits of the control set and the skeleton, carried to the
// skin through DFFD, that make a new rest hand.
#include <map>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "rig/rig.h"

namespace handrig {

/// The parameters, by name (all optional; a missing one leaves the hand as it is):
/// - `finger_length.NAME` for NAME in thumb, index, middle, ring, pinky: a factor (> 0) on the
///   digit's length beyond its base joint (MCP; the thumb's beyond its CMC), along its bone;
/// - `hand_thickness`: a factor (> 0) on the hand's thickness, palm to back, about the plane of the
///   skeleton;
/// - `thumb_spread`: degrees (-30..30) added to the thumb's abduction at rest, about its CMC.
using MorphParameters = std::map<std::string, double>;

/// The parameter names morph() knows.
std::vector<std::string> morph_parameter_names();

struct MorphResult {
  Rig rig;    ///< control points and joint centres moved; `mesh_path` unchanged (the caller sets it)
  Mesh mesh;  ///< the new rest skin: vertex order, faces and texture coordinates kept
};

/// Applies `parameters` to `rig` over its rest skin `mesh`. Constraint points stay on their
/// vertices (the skin follows them exactly), so the result passes check_rig_mesh. Throws
/// InputError for an unknown parameter or a value out of range, naming it.
MorphResult morph(const Rig& rig, const Mesh& mesh, const MorphParameters& parameters);

}  // namespace handrig
