#include "render/closed_surface.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

namespace handrig::render {

bool is_closed_outward(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles) {
  if (triangles.empty()) return false;
  // Each edge as its two ends, lower first, and the way the triangle runs along it (the low bit):
  // closed and consistently turned means every edge twice, once each way.
  std::vector<std::uint64_t> edges(triangles.size() * 3);
  const auto n = static_cast<int>(positions.size());
  for (const auto& t : triangles)
    for (int i : t)
      if (i < 0 || i >= n) return false;
  tbb::parallel_for(std::size_t(0), triangles.size(), [&](std::size_t f) {
    const auto& t = triangles[f];
    for (int i = 0; i < 3; ++i) {
      const auto a = static_cast<std::uint64_t>(t[i]), b = static_cast<std::uint64_t>(t[(i + 1) % 3]);
      edges[3 * f + i] = a < b ? (a << 33) | (b << 1) : (b << 33) | (a << 1) | 1;
    }
  });
  tbb::parallel_sort(edges.begin(), edges.end());
  for (std::size_t k = 0; k < edges.size(); k += 2) {
    if (k + 1 == edges.size() || (edges[k] >> 1) != (edges[k + 1] >> 1) || (edges[k] & 1) != 0 || (edges[k + 1] & 1) != 1)
      return false;
    if (k + 2 < edges.size() && (edges[k + 2] >> 1) == (edges[k] >> 1)) return false;  // a third use
  }
  double volume = 0;
  for (const auto& t : triangles) volume += glm::dot(positions[t[0]], glm::cross(positions[t[1]], positions[t[2]]));
  return volume > 0;
}

}  // namespace handrig::render
