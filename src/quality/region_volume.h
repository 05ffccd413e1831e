#pragma once
// Volume of a part of the skin: the faces all of whose vertices belong to some bones, closed by
// fans over the holes where the part was cut from the rest of the skin.
#include <span>
#include <vector>

#include "mesh/mesh.h"
#include "rig/bone_layout.h"

namespace handrig::quality {

/// Volume enclosed by the faces of `mesh` all of whose vertices belong to `joints` (bones.owner),
/// at `positions` (V entries), with each of the region's boundary loops (traced edge by edge) closed
/// by a fan from its centroid; mesh units cubed. Positive for counter-clockwise faces seen from outside.
double region_volume(const Mesh& mesh, std::span<const glm::dvec3> positions, const BoneLayout& bones,
                     const std::vector<int>& joints);

}  // namespace handrig::quality
