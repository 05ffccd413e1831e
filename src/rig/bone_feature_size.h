#pragma once
// The skin's local feature size along the skeleton, and how finely the mesh resolves it: per bone,
// how far the skin stands off it (the digit's half-thickness on a phalanx, the palm's on a
// metacarpal) and the length of the mesh's edges there. The auto-rig spaces its points from them.
#include <vector>

#include "mesh/mesh.h"
#include "rig/bone_layout.h"

namespace handrig {

struct BoneFeatureSize {
  double radius = 0;  ///< median distance from the bone to the vertices it owns, mesh units
  double edge = 0;    ///< mean length of the edges of the triangles it owns (all three corners), mesh units
};

/// Per joint of `bones` (bones.tips.size() entries), for `mesh` (rest, the vertices bones.owner
/// covers); a joint that owns no vertex (or no triangle) gets `fallback` for the radius (the edge).
std::vector<BoneFeatureSize> bone_feature_sizes(const Mesh& mesh, const BoneLayout& bones, double fallback);

}  // namespace handrig
