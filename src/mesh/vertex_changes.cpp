#include "mesh/vertex_changes.h"

#include <stdexcept>
#include <string>

#include <tbb/parallel_for.h>

namespace handrig {

void changed_vertices(std::span<const glm::dvec3> before, std::span<const glm::dvec3> now, std::vector<std::uint32_t>& out) {
  if (before.size() != now.size())
    throw std::invalid_argument("changed_vertices: " + std::to_string(before.size()) + " and " + std::to_string(now.size()) +
                                " vertices");
  out.clear();
  constexpr std::size_t kBlock = 1 << 15;
  const std::size_t blocks = (now.size() + kBlock - 1) / kBlock;
  std::vector<std::vector<std::uint32_t>> found(blocks);
  tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
    const std::size_t end = std::min(now.size(), (b + 1) * kBlock);
    for (std::size_t v = b * kBlock; v < end; ++v)
      if (now[v] != before[v]) found[b].push_back(static_cast<std::uint32_t>(v));
  });
  std::size_t total = 0;
  for (const auto& f : found) total += f.size();
  out.reserve(total);
  for (const auto& f : found) out.insert(out.end(), f.begin(), f.end());
}

}  // namespace handrig
