#include "render/skin_chunks.h"

#include <algorithm>
#include <numeric>

#include <tbb/parallel_for.h>

#include "dffd/box3.h"

namespace handrig::render {
namespace {

/// The 30-bit Morton code of a point with coordinates in [0, 1].
std::uint32_t morton(const glm::dvec3& unit) {
  const auto spread = [](double t) {
    std::uint32_t x = static_cast<std::uint32_t>(std::clamp(t, 0.0, 1.0) * 1023.0);
    x = (x | (x << 16)) & 0x030000FFu;
    x = (x | (x << 8)) & 0x0300F00Fu;
    x = (x | (x << 4)) & 0x030C30C3u;
    x = (x | (x << 2)) & 0x09249249u;
    return x;
  };
  return spread(unit.x) | (spread(unit.y) << 1) | (spread(unit.z) << 2);
}

}  // namespace

bool meet(const PixelRect& a, const PixelRect& b) {
  return !a.empty() && !b.empty() && a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

void SkinChunks::build(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles) {
  Box3 box;
  for (const auto& p : positions) box.extend(p);
  const glm::dvec3 size = box.empty() ? glm::dvec3(1) : glm::max(box.hi - box.lo, glm::dvec3(1e-12));
  std::vector<std::uint32_t> code(triangles.size());
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const auto& t = triangles[f];
    const glm::dvec3 centroid = (positions[t[0]] + positions[t[1]] + positions[t[2]]) / 3.0;
    code[f] = morton((centroid - box.lo) / size);
  }
  std::vector<std::size_t> order(triangles.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return code[a] < code[b]; });
  ordered_.resize(triangles.size());
  chunk_of_.resize(triangles.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    ordered_[k] = triangles[order[k]];
    chunk_of_[order[k]] = static_cast<std::uint32_t>(k / kTrianglesPerChunk);
  }
  constexpr std::uint32_t kNone = ~std::uint32_t(0);
  slot_of_.assign(positions.size(), kNone);
  vertex_at_.clear();
  vertex_at_.reserve(positions.size());
  for (const auto& t : ordered_)
    for (const int v : t)
      if (slot_of_[v] == kNone) slot_of_[v] = static_cast<std::uint32_t>(vertex_at_.size()), vertex_at_.push_back(static_cast<std::uint32_t>(v));
  for (std::uint32_t v = 0; v < positions.size(); ++v)
    if (slot_of_[v] == kNone) slot_of_[v] = static_cast<std::uint32_t>(vertex_at_.size()), vertex_at_.push_back(v);
  boxes_.resize((ordered_.size() + kTrianglesPerChunk - 1) / kTrianglesPerChunk);
  stale_.assign(boxes_.size(), 0);
  move_all(positions);
}

std::vector<std::array<int, 3>> SkinChunks::slotted() const {
  std::vector<std::array<int, 3>> out(ordered_.size());
  tbb::parallel_for(std::size_t(0), ordered_.size(), [&](std::size_t f) {
    for (int k = 0; k < 3; ++k) out[f][k] = static_cast<int>(slot_of_[ordered_[f][k]]);
  });
  return out;
}

void SkinChunks::bound(std::span<const glm::dvec3> positions, std::size_t chunk) {
  const std::size_t first = chunk * kTrianglesPerChunk, end = std::min(ordered_.size(), first + kTrianglesPerChunk);
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (std::size_t f = first; f < end; ++f)
    for (const int v : ordered_[f]) {
      const glm::vec3 p(positions[v]);
      lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
  boxes_[chunk] = {lo, hi};
}

void SkinChunks::move_all(std::span<const glm::dvec3> positions) {
  tbb::parallel_for(std::size_t(0), boxes_.size(), [&](std::size_t c) { bound(positions, c); });
}

void SkinChunks::moved_at(std::span<const glm::dvec3> positions, std::span<const std::uint32_t> triangles) {
  stale_list_.clear();
  for (const std::uint32_t f : triangles)
    if (const std::uint32_t c = chunk_of_[f]; !stale_[c]) stale_[c] = 1, stale_list_.push_back(c);
  tbb::parallel_for(std::size_t(0), stale_list_.size(), [&](std::size_t i) {
    bound(positions, stale_list_[i]);
    stale_[stale_list_[i]] = 0;
  });
}

std::vector<std::pair<std::size_t, std::size_t>> SkinChunks::runs_meeting(const glm::mat4& view_projection, int width,
                                                                          int height, const PixelRect& rect,
                                                                          int margin) const {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t first = 0; first < ordered_.size(); first += kTrianglesPerChunk) {
    const std::size_t count = std::min(kTrianglesPerChunk, ordered_.size() - first);
    const auto& [lo, hi] = boxes_[first / kTrianglesPerChunk];
    DamageRect chunk(view_projection, width, height);
    for (int k = 0; k < 8; ++k) chunk.add_point({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
    if (!meet(chunk.rect(margin), rect)) continue;
    if (!runs.empty() && runs.back().first + runs.back().second == first) runs.back().second += count;
    else runs.emplace_back(first, count);
  }
  return runs;
}

}  // namespace handrig::render
