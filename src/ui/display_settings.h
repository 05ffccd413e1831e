#pragma once
// What the editor window shows (the Display panel's toggles): plain data, no GL.
#include "ui/rig_scene.h"

namespace handrig::ui {

struct DisplaySettings {
  bool skin = true;
  bool wireframe = false;
  bool xray = false;
  bool controls = true;  ///< control points
  bool wrinkles = true;  ///< wrinkle lines
  bool skeleton = true;  ///< joints and bones
  bool cage = false;        ///< the DFFD box cage's corners and edges
  bool unassigned = false;  ///< control points in no wrinkle flagged with a warning ring
  bool grid = true;
  bool heat = false;       ///< colour the skin by the first selected control point's influence
  bool texture = true;     ///< the mesh file's base-colour texture on the skin, when it has one
  bool show_rest = false;  ///< the rest configuration instead of the posed one
  bool only_wrinkle = false;  ///< only the selected wrinkle's control points (all when none is selected)
  /// The selected wrinkle's influence: only its points, its influenced set ringed, the skin
  /// coloured by how far it moves when the wrinkle's DOF turns (editor/wrinkle_influence.h).
  bool influence = false;
  bool legend = true;  ///< the key of the point and line colours over the 3D view
};

/// The layers `handrig render` would draw for `display`, the heat map on `heat_point` (the first
/// selected control point) when asked for and there is one.
RigLayers layers_of(const DisplaySettings& display, std::optional<int> heat_point);

}  // namespace handrig::ui
