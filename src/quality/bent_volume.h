#pragma once
// The bent segments' volume change: how much volume a pose takes from (or gives to) the skin, over
// the rest volume of the bent segments.
//
// The change is the closed skin's, not a cut-out region's: a region cut from the skin must be closed
// by a surface nobody deforms (region_volume's fans), and when its cut runs where the bend moves
// the skin (at an MCP, across the webs) that made-up surface swings with the skin and its volume is
// counted as the segments'. On the family's coarse hand, the middle MCP 90 with the bundled rig's
// own deformation, the palm cut's fan gained 11% of the segments' volume while the skin lost 19%
// (the webs and the neighbours' skin drawn in), and the region measure read +6.6%. The closed skin
// needs no such surface; in a pose that bends one digit the rest of it is still or carried rigidly,
// so its change is the bend's.
#include <span>
#include <vector>

#include "mesh/mesh.h"
#include "rig/bone_layout.h"

namespace handrig::quality {

/// Signed volume of `triangles` at `positions` (tetrahedra from the origin), mesh units cubed: the
/// enclosed volume of a closed skin; for an open one, its change between two sets of positions does
/// not depend on the origin while the open edges stay where they are.
double signed_volume(const Mesh& mesh, std::span<const glm::dvec3> positions);

/// (signed_volume at `posed` - at the rest positions of `rest`) over the rest volume of the
/// segments (region_volume of `segments`, bones.owner per vertex of `rest`): -0.05 is 5% of the
/// bent segments' volume lost. `posed` has an entry per vertex of `rest`. 0 when the segments own
/// no closed-up volume (no faces).
double bent_volume_change(const Mesh& rest, std::span<const glm::dvec3> posed, const BoneLayout& bones, const std::vector<int>& segments);

}  // namespace handrig::quality
