#pragma once
// The heat layer: one control point's region of influence over the skin, as values in [0, 1] for
// render::Skin::heat. Computed when the heated point or the rest configuration changes, not per
// frame (Deformer::region_of_influence walks every frozen row).
#include <vector>

#include "dffd/deformer.h"
#include "rig/rig_deformer.h"

namespace handrig::ui {

/// Per vertex, the Sibson coordinate u_k(x) of the Deformer's control point `control` (0 outside
/// its region of influence), divided by the largest over the mesh so that the hottest vertex is 1.
/// `out` is resized to the vertex count V. Throws InputError when `control` is out of range.
void heat_of_control(const Deformer& deformer, int control, std::vector<float>& out);

/// The same for the rig point with id `point_id` (a RigDeformer's controls are in Rig::points
/// order). Throws InputError naming the id when the rig has no such point.
std::vector<float> rig_point_heat(const RigDeformer& rig, int point_id);

}  // namespace handrig::ui
