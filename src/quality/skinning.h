#pragma once
// The skinning a user would otherwise run, on the rig's skeleton: linear blend skinning (LBS),
// x' = sum_k w_k T_k(x), and dual-quaternion skinning (DQS, Kavan et al. 2007): the joints' rigid
// motions as unit dual quaternions, blended with the weights (each turned to the first's
// hemisphere), normalised, applied to x. T_k from forward_kinematics; joint -1 stays still.
#include <span>
#include <vector>

#include "quality/skin_weights.h"
#include "rig/rigid.h"

namespace handrig::quality {

/// LBS of `rest` (V vertices) with `weights` (V entries) and joint motions `world`.
std::vector<glm::dvec3> linear_blend(std::span<const glm::dvec3> rest, const VertexWeights& weights, const std::vector<Rigid>& world);

/// DQS of `rest` with `weights` and joint motions `world` (rotations orthonormal).
std::vector<glm::dvec3> dual_quaternion_blend(std::span<const glm::dvec3> rest, const VertexWeights& weights,
                                              const std::vector<Rigid>& world);

}  // namespace handrig::quality
