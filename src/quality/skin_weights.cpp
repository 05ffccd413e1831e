#include "quality/skin_weights.h"

#include "dffd/error.h"
#include "rig/linear_blend_skinning.h"

namespace handrig::quality {

VertexWeights distance_weights(std::span<const glm::dvec3> rest, const Skeleton& skeleton, const BoneLayout& bones) {
  const SkinWeights w = distance_skin_weights(rest, skeleton, bones);
  VertexWeights out(rest.size());
  for (std::size_t v = 0; v < rest.size(); ++v)
    for (int k = 0; k < 4; ++k)
      if (w.weights[v][k] > 0) out[v].push_back({w.joints[v][k], w.weights[v][k]});
  return out;
}

VertexWeights named_weights(const std::vector<std::vector<std::pair<std::string, double>>>& weights, const Skeleton& skeleton,
                            std::size_t vertex_count, const std::string& what) {
  if (weights.size() != vertex_count)
    throw InputError(what + ": skin weights for " + std::to_string(weights.size()) + " vertices, but the mesh has " +
                     std::to_string(vertex_count));
  VertexWeights out(vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    double total = 0;
    for (const auto& [name, w] : weights[v]) {
      if (!(w > 0)) continue;
      const std::optional<int> j = skeleton.find(name);
      out[v].push_back({j ? *j : -1, w});
      total += w;
    }
    for (Influence& i : out[v]) i.weight /= total;
  }
  return out;
}

}  // namespace handrig::quality
