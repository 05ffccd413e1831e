#include "render/vertex_normals.h"

namespace handrig::render {

std::vector<std::array<float, 3>> area_weighted_normals(std::span<const glm::dvec3> positions,
                                                        std::span<const std::array<int, 3>> triangles) {
  std::vector<glm::dvec3> sum(positions.size());
  for (const auto& t : triangles) {
    const glm::dvec3 n = glm::cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]);
    for (int k : t) sum[k] += n;
  }
  std::vector<std::array<float, 3>> normals(positions.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const double len = glm::length(sum[i]);
    normals[i] = len > 0 && std::isfinite(len)
                     ? std::array<float, 3>{float(sum[i].x / len), float(sum[i].y / len), float(sum[i].z / len)}
                     : std::array<float, 3>{0, 0, 1};
  }
  return normals;
}

}  // namespace handrig::render
