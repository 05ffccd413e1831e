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
  // Boundary edges have no twin in the region. Each loop of them, traced edge to edge (two loops
  // touching at a vertex stay two), is closed by a fan from its own centroid.
  std::multimap<int, int> boundary;  // a -> b for each boundary edge (a, b)
  for (const auto& [e, count] : edges)
    if (!edges.count({e.second, e.first})) boundary.emplace(e.first, e.second);
  while (!boundary.empty()) {
    std::vector<std::pair<int, int>> loop;
    auto it = boundary.begin();
    const int start = it->first;
    while (it != boundary.end()) {
      const auto [a, b] = *it;
      loop.emplace_back(a, b);
      boundary.erase(it);
      if (b == start) break;
      it = boundary.find(b);
    }
    glm::dvec3 q(0.0);
    for (const auto& [a, b] : loop) q += positions[a];
    q *= 1.0 / static_cast<double>(loop.size());
    for (const auto& [a, b] : loop) volume += glm::dot(positions[b], glm::cross(positions[a], q)) / 6;  // the cap (b, a, q)
  }
  return volume;
}

}  // namespace handrig::quality
