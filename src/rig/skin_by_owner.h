#pragma once
// The skin's vertices in one kd-tree whose nodes know which owning bones (bone_layout.h) lie below
// them: which vertices of the given owners lie in a sphere. The repair pass asks it for the skin
// inside each Delaunay cell's circumsphere whose owner may not take weight from one of the cell's
// points, so it runs natural neighbour queries only where a crossing link can be, not at every
// vertex. One descent per sphere for all owners asked, subtrees of other owners skipped.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace handrig {

class SkinByOwner {
 public:
  /// The vertices v of `rest` with `which[v]` set and `owner[v]` in -1 .. `owners` - 1. Kept by
  /// reference: `rest` must outlive it.
  SkinByOwner(std::span<const glm::dvec3> rest, std::span<const int> owner, std::span<const char> which, int owners);

  /// Appends to `out` the vertices (indices into `rest`) within sqrt(`squared_radius`) of
  /// `center` (the radius widened by a relative 1e-9, so possibly a few just outside) whose owner o
  /// has `owners[o + 1]` set, in no particular order.
  void in_ball(const glm::dvec3& center, double squared_radius, std::span<const char> owners, std::vector<int>& out) const;

 private:
  static constexpr int kLeaf = 16;
  static constexpr std::uint64_t kOverflow = std::uint64_t{1} << 63;  ///< owners + 1 past 62: no pruning by owner
  static std::uint64_t bit(int group) { return group < 63 ? std::uint64_t{1} << group : kOverflow; }
  struct Node {
    glm::dvec3 lo, hi;
    std::uint64_t groups = 0;  ///< bits of the owners (+ 1) below
    int first = 0, last = 0;
    int left = -1, right = -1;  ///< children; -1: a leaf
  };
  void build(int first, int last, int index);

  std::span<const glm::dvec3> x_;
  std::vector<int> points_;  ///< the vertices, in the tree's order
  std::vector<int> group_;   ///< per entry of points_: its owner + 1
  std::vector<Node> nodes_;  ///< in preorder: the root first
};

}  // namespace handrig
