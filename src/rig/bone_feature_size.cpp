#include "rig/bone_feature_size.h"

#include <algorithm>

namespace handrig {

std::vector<BoneFeatureSize> bone_feature_sizes(const Mesh& mesh, const BoneLayout& bones, double fallback) {
  const std::size_t n = bones.tips.size();
  std::vector<std::vector<double>> distances(n);
  for (std::size_t v = 0; v < bones.owner.size(); ++v)
    if (const int j = bones.owner[v]; j >= 0 && j < static_cast<int>(n)) distances[j].push_back(bones.owner_distance[v]);
  std::vector<double> edges(n, 0);
  std::vector<int> counted(n, 0);
  for (const auto& t : mesh.triangles) {
    const int j = bones.owner[t[0]];
    if (j < 0 || j >= static_cast<int>(n) || bones.owner[t[1]] != j || bones.owner[t[2]] != j) continue;
    for (int k = 0; k < 3; ++k) edges[j] += glm::distance(mesh.positions[t[k]], mesh.positions[t[(k + 1) % 3]]);
    counted[j] += 3;
  }
  std::vector<BoneFeatureSize> out(n, {fallback, fallback});
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double>& d = distances[j];
    if (!d.empty()) {
      std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
      out[j].radius = d[d.size() / 2];
    }
    if (counted[j] > 0) out[j].edge = edges[j] / counted[j];
  }
  return out;
}

}  // namespace handrig
