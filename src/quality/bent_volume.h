#pragma once
// The bent segments' volume change: how much volume a pose takes from (or gives to) the skin, over
// the rest volume of the bent segments.
//
// Neither figure closes a cut-out region with a made-up surface (region_volume's fans). The change
// is the closed skin's: where a cut runs where the bend moves the skin (at an MCP, across the webs)
// a fan over it swings with the skin and its volume was counted as the segments'. On the family's
// coarse hand, the middle MCP 90 with the bundled rig's own deformation, the palm cut's fan gained
// 11% of the segments' volume while the skin lost 19% (the webs and the neighbours' skin drawn in),
// and the region measure read +6.6%. In a pose that bends one digit the rest of the skin is still
// or carried rigidly, so the skin's change is the bend's. The rest volume is each segment's skin
// swept to its bone's line (rig/segment_volume.h: segments_rest_volume), which needs no surface
// over the cuts either: the fans made the same segments 34% smaller on the family's 1,374-vertex
// hand than on the bundled one (middle MCP's), the sweep 6%.
#include <span>
#include <vector>

#include "mesh/mesh.h"
#include "rig/bone_layout.h"

namespace handrig::quality {

/// (enclosed_volume at `posed` - at the rest positions of `rest`, mesh_queries.h) over segments_rest_volume(rest,
/// bones, segments): -0.05 is 5% of the bent segments' volume lost. `posed` has an entry per vertex of
/// `rest`. 0 when the segments own no skin.
double bent_volume_change(const Mesh& rest, std::span<const glm::dvec3> posed, const BoneLayout& bones, const std::vector<int>& segments);

}  // namespace handrig::quality
