#pragma once
// Linear blend skinning with distance-based weights: the baseline a rigger would otherwise pick,
// measured against DFFD on the same skeleton (src/quality, `handrig quality`).
#include <array>
#include <span>
#include <vector>

#include "rig/bone_layout.h"
#include "rig/skeleton.h"

namespace handrig {

/// Up to four bones per vertex: joint indices (-1: the forearm, which stays) and weights summing
/// to 1.
struct SkinWeights {
  std::vector<std::array<int, 4>> joints;
  std::vector<std::array<double, 4>> weights;
};

/// Weights from the distance d to each bone: the four nearest bones of different joints (the
/// forearm's bone, below the root joint, counts as one) weighted by 1 / d^power, normalised.
SkinWeights distance_skin_weights(std::span<const glm::dvec3> rest, const Skeleton& skeleton, const BoneLayout& bones,
                                  double power = 4);

/// x' = sum_k w_k T_{j_k}(x), with T from forward_kinematics (identity for the forearm). `out`
/// has as many entries as `rest`.
void linear_blend_skin(std::span<const glm::dvec3> rest, const SkinWeights& weights, const std::vector<Rigid>& world,
                       std::span<glm::dvec3> out);

}  // namespace handrig
