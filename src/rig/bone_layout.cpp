#include "rig/bone_layout.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>

#include "dffd/error.h"

namespace handrig {
namespace {

// The vertices in blocks of this many: the unit of threading, and of the bones' pruning.
constexpr std::size_t kVertexBlock = 256;

// A ball holding points: for a lower bound on their distance to a segment.
struct Ball {
  glm::dvec3 center;
  double radius;
};

Ball bounding_ball(std::span<const glm::dvec3> points) {
  glm::dvec3 lo = points.front(), hi = lo;
  for (const glm::dvec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  Ball b{(lo + hi) * 0.5, 0.0};
  for (const glm::dvec3& p : points) b.radius = std::max(b.radius, glm::distance(p, b.center));
  return b;
}

// The farthest t along `d` from `c` of the skin within `radius` of that line, or -1: a maximum, so
// the same whatever order the threads take the vertices in.
double reach_along(std::span<const glm::dvec3> rest, const glm::dvec3& c, const glm::dvec3& d, double radius) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, rest.size(), 4096), -1.0,
      [&](const tbb::blocked_range<std::size_t>& r, double reach) {
        for (std::size_t v = r.begin(); v != r.end(); ++v) {
          const glm::dvec3& x = rest[v];
          const double t = glm::dot(x - c, d);
          if (t > reach && glm::length(x - c - d * t) < radius) reach = t;
        }
        return reach;
      },
      [](double a, double b) { return std::max(a, b); });
}

}  // namespace

double segment_distance(const BoneSegment& s, const glm::dvec3& p) {
  const glm::dvec3 d = s.b - s.a;
  const double t = glm::dot(p - s.a, d) / glm::dot(d, d);
  // Past either end the nearest point is that end itself, not a + d t rounded: a place beyond a
  // joint is exactly as near to the bone into it as to the bone out of it, and that tie must fall
  // the same way in any units (in cm and m, a + (b - a) rounds differently).
  if (!(t > 0)) return glm::distance(p, s.a);
  if (t >= 1) return glm::distance(p, s.b);
  return glm::distance(p, s.a + d * t);
}

glm::dvec3 bone_direction(const Skeleton& skeleton, const BoneLayout& layout, int j) {
  glm::dvec3 mean;
  int children = 0;
  for (std::size_t k = 0; k < skeleton.size(); ++k)
    if (skeleton.joint(k).parent == j) mean += skeleton.joint(k).center, ++children;
  const glm::dvec3 c = skeleton.joint(j).center;
  return glm::normalize(children ? mean * (1.0 / children) - c : layout.tips[j] - c);
}

BoneLayout bone_layout(std::span<const glm::dvec3> rest, const Skeleton& skeleton, const std::map<std::string, glm::dvec3>& tips) {
  BoneLayout layout;
  const int n = static_cast<int>(skeleton.size());
  std::vector<std::vector<int>> children(n);
  for (int j = 0; j < n; ++j)
    if (skeleton.joint(j).parent >= 0) children[skeleton.joint(j).parent].push_back(j);
  layout.tips.resize(n);
  for (int j = 0; j < n; ++j) {
    const Joint& joint = skeleton.joint(j);
    for (const int c : children[j]) layout.segments.push_back({j, joint.center, skeleton.joint(c).center});
    if (!children[j].empty()) {
      layout.tips[j] = skeleton.joint(children[j].front()).center;
      continue;
    }
    if (joint.parent < 0 && n == 1) throw InputError("the skeleton is a single joint: it has no bones");
    if (joint.parent < 0)
      throw InputError("joint " + joint.name + " has neither a parent nor children: the skeleton must be one tree");
    if (const auto tip = tips.find(joint.name.substr(0, joint.name.find('_')) + "_tip");
        tip != tips.end() && glm::distance(tip->second, joint.center) > 0) {
      layout.tips[j] = tip->second;
      layout.segments.push_back({j, joint.center, layout.tips[j]});
      continue;
    }
    const glm::dvec3 from = skeleton.joint(joint.parent).center;
    const glm::dvec3 d = glm::normalize(joint.center - from);
    const double radius = 0.45 * glm::distance(joint.center, from);
    const double reach = reach_along(rest, joint.center, d, radius);
    if (reach <= 0) throw InputError("joint " + joint.name + " has no skin beyond it: does the skeleton sit in the mesh?");
    layout.tips[j] = joint.center + d * reach;
    layout.segments.push_back({j, joint.center, layout.tips[j]});
  }

  const int root = skeleton.order().front();
  const glm::dvec3 up = bone_direction(skeleton, layout, root);
  const std::size_t v_count = rest.size();
  layout.owner.assign(v_count, -1);
  layout.runner_up.assign(v_count, -1);
  layout.owner_distance.assign(v_count, INFINITY);
  layout.runner_up_distance.assign(v_count, INFINITY);
  // Each block of vertices scans the bones in their order, as one vertex at a time would, but
  // skips a bone that cannot come nearer than the vertex's runner-up so far: the block's ball
  // bounds its distance from below, and a bone that is not strictly nearer changes nothing.
  const glm::dvec3 root_center = skeleton.joint(root).center;
  tbb::parallel_for(std::size_t(0), (v_count + kVertexBlock - 1) / kVertexBlock, [&](std::size_t block) {
    const std::size_t first = block * kVertexBlock, last = std::min(v_count, first + kVertexBlock);
    const Ball ball = bounding_ball(rest.subspan(first, last - first));
    std::vector<double> lower(layout.segments.size());
    for (std::size_t k = 0; k < layout.segments.size(); ++k)
      lower[k] = segment_distance(layout.segments[k], ball.center) - ball.radius;
    for (std::size_t v = first; v < last; ++v) {
      const glm::dvec3& x = rest[v];
      double best = INFINITY, second = INFINITY;
      int best_joint = -1, second_joint = -1;
      for (std::size_t k = 0; k < layout.segments.size(); ++k) {
        // Rounding: the bound is kept only when it is clear of `second` by a relative 1e-9.
        if (lower[k] > second * (1 + 1e-9)) continue;
        const BoneSegment& s = layout.segments[k];
        const double d = segment_distance(s, x);
        if (d < best) {
          if (s.joint != best_joint) second = best, second_joint = best_joint;
          best = d, best_joint = s.joint;
        } else if (d < second && s.joint != best_joint) {
          second = d, second_joint = s.joint;
        }
      }
      layout.owner_distance[v] = best;
      layout.runner_up[v] = second_joint;
      layout.runner_up_distance[v] = second;
      if (glm::dot(x - root_center, up) >= 0) layout.owner[v] = best_joint;  // below the root: the forearm
    }
  });
  return layout;
}

}  // namespace handrig
