#include "quality/region_volume.h"

#include <algorithm>
#include <map>

namespace handrig::quality {

double region_volume(const Mesh& mesh, std::span<const glm::dvec3> positions, const BoneLayout& bones,
                     const std::vector<int>& joints) {
  const auto in = [&](int v) { return std::find(joints.begin(), joints.end(), bones.owner[v]) != joints.end(); };
  std::map<std::pair<int, int>, int> edges;  // directed edge -> count in the region
  double volume = 0;
  for (const auto& t : mesh.triangles) {
    if (!in(t[0]) || !in(t[1]) || !in(t[2])) continue;
    volume += glm::dot(positions[t[0]], glm::cross(positions[t[1]], positions[t[2]])) / 6;
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  // Boundary edges have no twin in the region; their loops are closed by fans from their centroids.
  std::vector<std::pair<int, int>> boundary;
  for (const auto& [e, count] : edges)
    if (!edges.count({e.second, e.first})) boundary.push_back(e);
  std::map<int, int> parent;
  const auto find = [&](int v) {
    if (!parent.count(v)) parent[v] = v;
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& [a, b] : boundary) parent[find(a)] = find(b);
  std::map<int, std::pair<glm::dvec3, int>> centroid;
  for (const auto& [a, b] : boundary) {
    auto& c = centroid[find(a)];
    c.first += positions[a];
    ++c.second;
  }
  for (const auto& [a, b] : boundary) {
    const auto& c = centroid[find(a)];
    const glm::dvec3 q = c.first * (1.0 / c.second);
    volume += glm::dot(positions[b], glm::cross(positions[a], q)) / 6;  // the cap triangle (b, a, q)
  }
  return volume;
}

}  // namespace handrig::quality
