#pragma once
// The rest volume of some segments' skin without closing the cuts between them: the measure that
// `handrig quality`'s bent-segment volume divides by (quality/bent_volume.h: segment_volume), here so that the
// auto-rig can calibrate its inflation points (inflation_calibration.h) against the same figure.
#include <vector>

#include "mesh/mesh.h"
#include "rig/bone_layout.h"

namespace handrig {

/// Rest volume of the skin of `segments` (joints; bones.owner per vertex of `mesh`): each face's
/// corners owned by one of them each take a third of the face's flux of (x - P(x)) / 2, P(x) the
/// nearest point of the line through the owner's bone (its segment nearest the face) - a field of
/// divergence 1 that crosses no cut square to the bone. Mesh units cubed; a tube around a straight
/// bone, cut square to it, gives its volume exactly.
double segments_rest_volume(const Mesh& mesh, const BoneLayout& bones, const std::vector<int>& segments);

}  // namespace handrig
