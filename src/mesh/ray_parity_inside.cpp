#include "mesh/ray_parity_inside.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace handrig::mesh_detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

}  // namespace

RayParityInside::RayParityInside(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles)
    : x_(positions), t_(triangles) {
  if (x_.empty() || t_.empty()) return;
  using Box = std::pair<glm::dvec3, glm::dvec3>;
  const Box box = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, x_.size(), 1 << 16), Box{x_[0], x_[0]},
      [&](const tbb::blocked_range<std::size_t>& r, Box b) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) b.first = glm::min(b.first, x_[i]), b.second = glm::max(b.second, x_[i]);
        return b;
      },
      [](const Box& a, const Box& b) { return Box{glm::min(a.first, b.first), glm::max(a.second, b.second)}; });
  lo_ = box.first, hi_ = box.second;
  // Cells of about twice the triangles' mean (y, z) extent: a few triangles per cell and surface
  // layer crossed by the column.
  const double ey = hi_.y - lo_.y, ez = hi_.z - lo_.z;
  const double target = std::max(1.0, static_cast<double>(t_.size()) / 2);
  double h = std::sqrt(std::max(ey * ez, 1e-300) / target);
  if (!(h > 0) || !std::isfinite(h)) h = std::max({ey, ez, 1.0});
  h = std::max({h, ey / 4096, ez / 4096});
  inv_h_ = 1 / h;
  ny_ = std::clamp(static_cast<int>(std::ceil(ey * inv_h_)), 1, 4096);
  nz_ = std::clamp(static_cast<int>(std::ceil(ez * inv_h_)), 1, 4096);
  // Each triangle's range of cells, then the cells' triangles by a counting sort: counted and
  // filled in parallel (atomic counters), each cell's list then sorted, so that it holds its
  // triangles in ascending order whatever the threads did.
  std::vector<std::array<int, 4>> ranges(t_.size());
  const std::size_t cell_count = static_cast<std::size_t>(ny_) * nz_;
  std::vector<std::atomic<int>> count(cell_count + 1);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, t_.size(), 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t f = r.begin(); f < r.end(); ++f) {
      const glm::dvec3 &a = x_[t_[f][0]], &b = x_[t_[f][1]], &c = x_[t_[f][2]];
      const int c0 = cell_of(std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z}));
      const int c1 = cell_of(std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z}));
      ranges[f] = {c0 / nz_, c1 / nz_, c0 % nz_, c1 % nz_};
      for (int i = ranges[f][0]; i <= ranges[f][1]; ++i)
        for (int j = ranges[f][2]; j <= ranges[f][3]; ++j)
          count[static_cast<std::size_t>(i) * nz_ + j + 1].fetch_add(1, std::memory_order_relaxed);
    }
  });
  first_.resize(cell_count + 1);
  first_[0] = 0;
  for (std::size_t c = 1; c <= cell_count; ++c) first_[c] = first_[c - 1] + count[c].load(std::memory_order_relaxed);
  for (std::size_t c = 0; c < cell_count; ++c) count[c].store(first_[c], std::memory_order_relaxed);
  cells_.resize(first_.back());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, t_.size(), 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t f = r.begin(); f < r.end(); ++f)
      for (int i = ranges[f][0]; i <= ranges[f][1]; ++i)
        for (int j = ranges[f][2]; j <= ranges[f][3]; ++j)
          cells_[count[static_cast<std::size_t>(i) * nz_ + j].fetch_add(1, std::memory_order_relaxed)] = static_cast<int>(f);
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cell_count, 1 << 12), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t c = r.begin(); c < r.end(); ++c) std::sort(cells_.begin() + first_[c], cells_.begin() + first_[c + 1]);
  });
}

int RayParityInside::cell_of(double y, double z) const {
  // Monotone in y and z (a subtraction, a product by a positive number, a floor, a clamp), so a
  // point within a triangle's box falls in one of the cells the box was binned in.
  const int i = std::clamp(static_cast<int>(std::floor((y - lo_.y) * inv_h_)), 0, ny_ - 1);
  const int j = std::clamp(static_cast<int>(std::floor((z - lo_.z) * inv_h_)), 0, nz_ - 1);
  return i * nz_ + j;
}

namespace {

/// Whether the ray from `p` along +axis (0, 1, 2: x, y, z) crosses triangle (a, b, c): 1 or 0;
/// -1 when p lies on it, -2 when the ray meets its edges or vertices (or it is seen edge-on).
/// With the coordinates taken cyclically from the axis, the sign of the triangle's shadow on the
/// other two is that of its normal along the axis, and the plane lies ahead when p is behind it.
int crossing(int axis, const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  if (a[axis] < p[axis] && b[axis] < p[axis] && c[axis] < p[axis]) return 0;  // behind the ray's start
  if ((p[u] < a[u] && p[u] < b[u] && p[u] < c[u]) || (p[u] > a[u] && p[u] > b[u] && p[u] > c[u]) ||
      (p[v] < a[v] && p[v] < b[v] && p[v] < c[v]) || (p[v] > a[v] && p[v] > b[v] && p[v] > c[v]))
    return 0;
  const K::Point_2 q(p[u], p[v]), a2(a[u], a[v]), b2(b[u], b[v]), c2(c[u], c[v]);
  const int s0 = CGAL::orientation(a2, b2, q), s1 = CGAL::orientation(b2, c2, q), s2 = CGAL::orientation(c2, a2, q);
  const bool none_negative = s0 >= 0 && s1 >= 0 && s2 >= 0, none_positive = s0 <= 0 && s1 <= 0 && s2 <= 0;
  if (!none_negative && !none_positive) return 0;  // the ray's line misses the triangle
  if (s0 == 0 || s1 == 0 || s2 == 0) return -2;
  const int side = CGAL::orientation(K::Point_3(a.x, a.y, a.z), K::Point_3(b.x, b.y, b.z), K::Point_3(c.x, c.y, c.z),
                                     K::Point_3(p.x, p.y, p.z));
  if (side == 0) return -1;
  return side == -s0 ? 1 : 0;
}

}  // namespace

std::optional<bool> RayParityInside::contains(const glm::dvec3& p) const {
  if (t_.empty()) return false;
  for (int k = 0; k < 3; ++k)
    if (!(p[k] > lo_[k] && p[k] < hi_[k])) return false;  // outside the box, or on it
  const int cell = cell_of(p.y, p.z);
  int crossings = 0;
  bool clear = true;
  for (int e = first_[cell]; e < first_[cell + 1] && clear; ++e) {
    const auto& t = t_[cells_[e]];
    const int c = crossing(0, p, x_[t[0]], x_[t[1]], x_[t[2]]);
    if (c == -1) return false;  // on the surface
    clear = c != -2;
    crossings += c == 1;
  }
  if (clear) return crossings % 2 == 1;
  // Rare: the rays along y and z, through every triangle.
  for (const int axis : {1, 2}) {
    crossings = 0;
    clear = true;
    for (std::size_t f = 0; f < t_.size() && clear; ++f) {
      const int c = crossing(axis, p, x_[t_[f][0]], x_[t_[f][1]], x_[t_[f][2]]);
      if (c == -1) return false;
      clear = c != -2;
      crossings += c == 1;
    }
    if (clear) return crossings % 2 == 1;
  }
  return std::nullopt;
}

bool is_closed_oriented(std::size_t vertex_count, std::span<const std::array<int, 3>> triangles) {
  // Every directed edge (a, b) as its undirected edge (low, high) and one bit for its direction,
  // sorted in parallel: each edge must occur twice, once each way.
  std::vector<std::uint64_t> edges(3 * triangles.size());
  std::atomic<bool> ok = true;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangles.size(), 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t f = r.begin(); f < r.end(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = triangles[f][k], b = triangles[f][(k + 1) % 3];
        if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= vertex_count || a == b) ok = false;
        const std::uint64_t lo = static_cast<std::uint32_t>(std::min(a, b)), hi = static_cast<std::uint32_t>(std::max(a, b));
        edges[3 * f + k] = (lo << 32 | hi) << 1 | (a > b ? 1 : 0);
      }
  });
  if (!ok || edges.size() % 2) return false;
  tbb::parallel_sort(edges.begin(), edges.end());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, edges.size() / 2, 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t e = r.begin(); e < r.end(); ++e)
      if ((edges[2 * e] & 1) != 0 || edges[2 * e + 1] != edges[2 * e] + 1) ok = false;
  });
  return ok;
}

}  // namespace handrig::mesh_detail
