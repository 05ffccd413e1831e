#include "render/closed_surface.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace handrig::render {

bool is_closed_outward(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles) {
  if (triangles.empty()) return false;
  const auto key = [](int a, int b) { return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b); };
  std::vector<std::uint64_t> edges;
  edges.reserve(triangles.size() * 3);
  const auto n = static_cast<int>(positions.size());
  for (const auto& t : triangles)
    for (int i = 0; i < 3; ++i) {
      if (t[i] < 0 || t[i] >= n) return false;
      edges.push_back(key(t[i], t[(i + 1) % 3]));
    }
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;  // an edge used twice one way
  for (const std::uint64_t e : edges)
    if (!std::binary_search(edges.begin(), edges.end(), (e << 32) | (e >> 32))) return false;
  double volume = 0;
  for (const auto& t : triangles) volume += glm::dot(positions[t[0]], glm::cross(positions[t[1]], positions[t[2]]));
  return volume > 0;
}

}  // namespace handrig::render
