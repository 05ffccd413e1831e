#pragma once
// Knuckle points: an inflation point over the back of each MCP, where the metacarpal's head
// stands out of the bent finger.
//
// At an MCP bend the wrinkle line turns by half the angle and keeps its distance from the joint's
// centre, and the points on either side turn with their bones: the skin between them spans the
// knuckle's corner by chords and loses volume there (at the middle MCP 90 of the family's coarse hand,
// 1,374 vertices, the skin carried rigidly by each vertex's own bone loses 12% of the bent
// segments' volume, most of it on the back of the knuckle). A knuckle point sits on the back at the
// joint's plane, out from the joint's centre `reach` times as far as the skin there (reach
// 1/cos(45 degrees): at 90 degrees, turned by half the angle, it stands at the corner of the
// metacarpal's and the phalanx's backs); it moves with the wrinkle line and weighs more as the
// joint bends, which pulls the skin of the knuckle out towards that corner.
#include <vector>

#include "mesh/mesh.h"
#include "rig/bone_layout.h"
#include "rig/skeleton.h"

namespace handrig {

/// A knuckle point: the joint whose line moves it, and where it sits at rest (mesh units).
struct KnucklePoint {
  int joint = -1;
  glm::dvec3 position;
  glm::dvec3 foot;  ///< the skin below it: the centre plus (position - centre) / reach
};

/// One knuckle point for each joint of `skeleton` named `*_mcp` with a flex DOF (its first). The
/// back is -(axis x bone direction) (bone_layout.h's direction; positive flex turns the bone
/// towards the palm); the skin's distance there is the farthest of the vertices of the joint's
/// bone and its parent's (`bones.owner`) along the back within a quarter of the joint's bone length
/// of the line from the centre along the back. None where no such vertex lies on the back. `reach`
/// > 1; `rest` has an entry per vertex of `bones.owner`.
std::vector<KnucklePoint> knuckle_points(std::span<const glm::dvec3> rest, const Skeleton& skeleton, const BoneLayout& bones,
                                         double reach);

}  // namespace handrig
