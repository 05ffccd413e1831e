#pragma once
// The procedural hand's skin as a mesh: the implicit HandShape meshed with a flat wrist cut at
// y = 0, its vertices then put exactly on the level set.
#include "mesh/hand_shape.h"
#include "mesh/mesh.h"

namespace handrig::hand_detail {

/// Meshes `shape` with edges of at most about `edge_length` cm, cut flat at y = 0, and snaps it.
Mesh mesh_hand_skin(const HandShape& shape, double edge_length);

/// Moves every vertex of `mesh` onto the skin of `shape` by Newton steps along the gradient:
/// vertices of the wrist cap (|y| <= 1e-4 cm) go to y = 0 exactly, vertices of the cap's border
/// (cap vertices next to others) then move within the plane onto the skin, the others onto the
/// skin.
void snap_to_skin(Mesh& mesh, const HandShape& shape);

}  // namespace handrig::hand_detail
