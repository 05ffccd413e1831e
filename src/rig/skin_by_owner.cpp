#include "rig/skin_by_owner.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <tbb/parallel_invoke.h>

namespace handrig {

namespace {

/// The nodes of a subtree over n points: one, and those of both halves when it splits.
int node_count(int n, int leaf) { return n <= leaf ? 1 : 1 + node_count(n / 2, leaf) + node_count(n - n / 2, leaf); }

}  // namespace

SkinByOwner::SkinByOwner(std::span<const glm::dvec3> rest, std::span<const int> owner, std::span<const char> which, int owners)
    : x_(rest) {
  for (std::size_t v = 0; v < rest.size(); ++v)
    if (which[v] && owner[v] >= -1 && owner[v] < owners) points_.push_back(static_cast<int>(v));
  if (points_.empty()) return;
  std::vector<int> group_of(rest.size(), -1);
  for (const int v : points_) group_of[v] = owner[v] + 1;
  nodes_.resize(node_count(static_cast<int>(points_.size()), kLeaf));
  build(0, static_cast<int>(points_.size()), 0);
  group_.resize(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) group_[i] = group_of[points_[i]];
  // The owners' bits, children before their parents (a node's subtree follows it).
  for (std::size_t k = nodes_.size(); k-- > 0;) {
    Node& n = nodes_[k];
    n.groups = 0;
    if (n.left < 0) {
      for (int i = n.first; i < n.last; ++i) n.groups |= bit(group_[i]);
    } else {
      n.groups = nodes_[n.left].groups | nodes_[n.right].groups;
    }
  }
}

void SkinByOwner::build(int first, int last, int index) {
  Node& n = nodes_[index];
  n.first = first, n.last = last;
  n.lo = glm::dvec3(INFINITY), n.hi = glm::dvec3(-INFINITY);
  for (int i = first; i < last; ++i) n.lo = glm::min(n.lo, x_[points_[i]]), n.hi = glm::max(n.hi, x_[points_[i]]);
  if (last - first <= kLeaf) return;
  const glm::dvec3 extent = n.hi - n.lo;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  const int mid = first + (last - first) / 2;
  std::nth_element(points_.begin() + first, points_.begin() + mid, points_.begin() + last,
                   [&](int a, int b) { return x_[a][axis] < x_[b][axis] || (x_[a][axis] == x_[b][axis] && a < b); });
  // Nodes in preorder: the left subtree right after its parent, the right one after it; the two
  // halves own disjoint points and nodes, so large ones are built side by side.
  n.left = index + 1;
  n.right = index + 1 + node_count(mid - first, kLeaf);
  const int left = n.left, right = n.right;
  if (last - first > (1 << 16))
    tbb::parallel_invoke([&] { build(first, mid, left); }, [&] { build(mid, last, right); });
  else
    build(first, mid, left), build(mid, last, right);
}

void SkinByOwner::in_ball(const glm::dvec3& center, double squared_radius, std::span<const char> owners, std::vector<int>& out) const {
  if (nodes_.empty()) return;
  std::uint64_t want = 0;
  for (std::size_t o = 0; o < owners.size(); ++o)
    if (owners[o]) want |= bit(static_cast<int>(o));
  if (want == 0) return;
  const double r = std::sqrt(squared_radius) * (1 + 1e-9) + 1e-300;
  const double r2 = r * r;
  const auto wanted = [&](int group) { return static_cast<std::size_t>(group) < owners.size() && owners[group]; };
  std::array<int, 128> stack;
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if ((n.groups & want) == 0) continue;
    const glm::dvec3 near = glm::max(glm::max(n.lo - center, center - n.hi), glm::dvec3(0));
    if (glm::dot(near, near) * (1 - 1e-12) > r2) continue;
    const glm::dvec3 far = glm::max(glm::abs(n.lo - center), glm::abs(n.hi - center));
    const bool whole = glm::dot(far, far) * (1 + 1e-12) <= r2;
    if (n.left < 0 || whole) {
      for (int i = n.first; i < n.last; ++i) {
        if (!wanted(group_[i])) continue;
        const glm::dvec3 d = x_[points_[i]] - center;
        if (whole || glm::dot(d, d) <= r2) out.push_back(points_[i]);
      }
      continue;
    }
    stack[top++] = n.left;
    stack[top++] = n.right;
  }
}

}  // namespace handrig
