// digit_gaps (digit_gap_layers.h): each digit vertex's nearest skin vertex of another digit, from
// one kd-tree over all digit vertices whose nodes know which digits lie below them, so a query
// skips both boxes farther than the best so far and subtrees of its own digit alone. The cost
// grows as V log V, not with the number of other-digit vertices within the cap of each vertex (the
// grid of cubes it replaced scanned all of those: x4 vertices gave x10 time).
#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "rig/digit_gap_layers.h"

namespace handrig {
namespace {

/// A static kd-tree of points labelled by a small number (a digit's rank), in leaves of a few.
class LabelledTree {
 public:
  LabelledTree(std::span<const glm::dvec3> positions, std::vector<int> points, std::span<const int> rank)
      : x_(positions), rank_(rank), points_(std::move(points)) {
    if (!points_.empty()) build(0, static_cast<int>(points_.size()));
  }

  /// The nearest point whose rank is not `own`, strictly nearer than `best` on entry, ties to the
  /// lower index: updates `best` and `across` (left as they are when none is nearer).
  void nearest_other(const glm::dvec3& p, int own, double& best, int& across) const {
    if (nodes_.empty()) return;
    const std::uint64_t own_bit = bit(own);
    std::array<int, 64> stack;
    int top = 0;
    stack[top++] = static_cast<int>(nodes_.size()) - 1;  // the root, built last
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if ((n.labels & ~own_bit) == 0 && !(n.labels & kOverflow)) continue;
      if (box_distance(n, p) > best) continue;
      if (n.left < 0) {
        for (int i = n.first; i < n.last; ++i) {
          const int u = points_[i];
          if (rank_[u] == own) continue;
          const double d = glm::distance(p, x_[u]);
          if (d < best || (d == best && across >= 0 && u < across)) best = d, across = u;
        }
        continue;
      }
      // The nearer child last, so it is searched first.
      const bool left_first = box_distance(nodes_[n.left], p) <= box_distance(nodes_[n.right], p);
      stack[top++] = left_first ? n.right : n.left;
      stack[top++] = left_first ? n.left : n.right;
    }
  }

 private:
  static constexpr std::uint64_t kOverflow = std::uint64_t{1} << 63;  ///< a rank past 62: no pruning by label
  static std::uint64_t bit(int rank) { return rank < 63 ? std::uint64_t{1} << rank : kOverflow; }
  struct Node {
    glm::dvec3 lo, hi;
    std::uint64_t labels = 0;
    int first = 0, last = 0;
    int left = -1, right = -1;  ///< its children; -1: a leaf
  };
  static double box_distance(const Node& n, const glm::dvec3& p) {
    const glm::dvec3 d = glm::max(glm::max(n.lo - p, p - n.hi), glm::dvec3(0));
    return glm::length(d) * (1 - 1e-12);  // rounded down a little: a box is never skipped by rounding
  }
  static constexpr int kLeaf = 8;

  int build(int first, int last) {
    Node n;
    n.first = first, n.last = last;
    n.lo = glm::dvec3(INFINITY), n.hi = glm::dvec3(-INFINITY);
    for (int i = first; i < last; ++i) {
      n.lo = glm::min(n.lo, x_[points_[i]]), n.hi = glm::max(n.hi, x_[points_[i]]);
      n.labels |= bit(rank_[points_[i]]);
    }
    if (last - first > kLeaf) {
      const glm::dvec3 extent = n.hi - n.lo;
      const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
      const int mid = first + (last - first) / 2;
      std::nth_element(points_.begin() + first, points_.begin() + mid, points_.begin() + last,
                       [&](int a, int b) { return x_[a][axis] < x_[b][axis]; });
      n.left = build(first, mid);
      n.right = build(mid, last);
    }
    nodes_.push_back(n);
    return static_cast<int>(nodes_.size()) - 1;
  }

  std::span<const glm::dvec3> x_;
  std::span<const int> rank_;
  std::vector<int> points_;
  std::vector<Node> nodes_;
};

}  // namespace

DigitGaps digit_gaps(std::span<const glm::dvec3> positions, const std::vector<int>& digit, double cap) {
  DigitGaps gaps{std::vector<double>(positions.size(), cap), std::vector<int>(positions.size(), -1)};
  std::vector<int> digits;
  for (std::size_t v = 0; v < positions.size(); ++v)
    if (digit[v] >= 0 && std::find(digits.begin(), digits.end(), digit[v]) == digits.end()) digits.push_back(digit[v]);
  if (digits.size() < 2 || !(cap > 0)) return gaps;
  std::sort(digits.begin(), digits.end());
  std::vector<int> rank(positions.size(), -1), skin;
  for (std::size_t v = 0; v < positions.size(); ++v)
    if (digit[v] >= 0) {
      rank[v] = static_cast<int>(std::lower_bound(digits.begin(), digits.end(), digit[v]) - digits.begin());
      skin.push_back(static_cast<int>(v));
    }
  const LabelledTree tree(positions, skin, rank);
  // Each query starts from the vertex the one before it in its chunk found (mesh order keeps
  // neighbours near), when that is of another digit and within the cap: a bound that prunes most of
  // the tree. The answer is the same from any start: every point at the least distance is still
  // looked at (boxes at that distance are never skipped), and ties go to the lower index.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, positions.size(), 1024), [&](const tbb::blocked_range<std::size_t>& r) {
    int last = -1;
    for (std::size_t v = r.begin(); v < r.end(); ++v) {
      if (rank[v] < 0) continue;
      if (last >= 0 && rank[last] != rank[v])
        if (const double d = glm::distance(positions[v], positions[last]); d < cap) gaps.gap[v] = d, gaps.across[v] = last;
      tree.nearest_other(positions[v], rank[v], gaps.gap[v], gaps.across[v]);
      if (gaps.across[v] >= 0) last = gaps.across[v];
    }
  });
  return gaps;
}

}  // namespace handrig
