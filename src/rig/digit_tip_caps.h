#pragma once
// Caps of control points beyond each digit's tip, moved by the digit's last joint: the skin of a
// fingertip is then enclosed by points that move with it, and takes no weight from points that
// stay still (the cage, the palm's) across the air beyond the tip.
#include <span>
#include <vector>

#include "mesh/mesh.h"
#include "rig/bone_layout.h"

namespace handrig {

struct TipCapPoint {
  glm::dvec3 position;
  int joint = -1;  ///< the last joint whose bone ends at the tip
};

/// For each joint of `skeleton` without children: a cap over the end of its bone (bones.tips),
/// on a hemisphere about the tip's sphere (centre `radius` in from the tip along the bone, `radius`
/// the joint's entry of `radii`, bone_radii.h) grown by `offset` (mesh units): its pole and two
/// rings, at 35 and 70 degrees from the bone, their points about `spacing` apart (mesh units, > 0).
/// A point inside the skin is pushed out along its ray from the centre; one whose nearest skin
/// vertex belongs to another bone (a curled tip near the palm) is left out. Deterministic.
std::vector<TipCapPoint> digit_tip_caps(const Mesh& mesh, const Skeleton& skeleton, const BoneLayout& bones,
                                        std::span<const double> radii, double offset, double spacing);

}  // namespace handrig
