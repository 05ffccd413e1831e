#pragma once
// Skin weights for the baselines: per vertex, the joints that move it and how much (joint -1: the
// forearm below the root, which no joint moves). Either a file's own weights, given by the rig's
// joint names, or distance weights (rig/linear_blend_skinning.h).
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "rig/bone_layout.h"
#include "rig/skeleton.h"

namespace handrig::quality {

struct Influence {
  int joint = -1;  ///< skeleton index, -1: does not move
  double weight = 0;
};

/// Per vertex, its influences (weights > 0, summing to 1).
using VertexWeights = std::vector<std::vector<Influence>>;

/// The four nearest bones' 1 / d^4 weights (distance_skin_weights), V vertices.
VertexWeights distance_weights(std::span<const glm::dvec3> rest, const Skeleton& skeleton, const BoneLayout& bones);

/// Weights given per vertex as (joint name, weight): names the skeleton does not have (an empty
/// name: a file joint that is not a hand joint) go to -1. Zero and negative weights are dropped;
/// the rest are normalised to sum 1; a vertex with none left does not move. Throws InputError
/// (naming `what`) when the count is not `vertex_count`.
VertexWeights named_weights(const std::vector<std::vector<std::pair<std::string, double>>>& weights, const Skeleton& skeleton,
                            std::size_t vertex_count, const std::string& what);

}  // namespace handrig::quality
