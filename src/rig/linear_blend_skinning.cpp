#include "rig/linear_blend_skinning.h"

#include <algorithm>
#include <cmath>

namespace handrig {

SkinWeights distance_skin_weights(std::span<const glm::dvec3> rest, const Skeleton& skeleton, const BoneLayout& bones,
                                  double power) {
  std::vector<BoneSegment> segments = bones.segments;
  const int root = skeleton.order().front();
  const glm::dvec3 c = skeleton.joint(root).center;
  const glm::dvec3 up = bone_direction(skeleton, bones, root);
  segments.push_back({-1, c, c - up * glm::distance(c, bones.tips[root])});  // the forearm
  SkinWeights out;
  out.joints.resize(rest.size());
  out.weights.resize(rest.size());
  std::vector<std::pair<double, int>> nearest;
  for (std::size_t v = 0; v < rest.size(); ++v) {
    nearest.clear();
    for (const BoneSegment& s : segments) {
      const double d = std::max(segment_distance(s, rest[v]), 1e-9);
      const auto same = std::find_if(nearest.begin(), nearest.end(), [&](const auto& n) { return n.second == s.joint; });
      if (same == nearest.end())
        nearest.emplace_back(d, s.joint);
      else
        same->first = std::min(same->first, d);
    }
    std::sort(nearest.begin(), nearest.end());
    double total = 0;
    for (int k = 0; k < 4; ++k) {
      const bool used = k < static_cast<int>(nearest.size());
      out.joints[v][k] = used ? nearest[k].second : -1;
      out.weights[v][k] = used ? std::pow(nearest[k].first, -power) : 0;
      total += out.weights[v][k];
    }
    for (double& w : out.weights[v]) w /= total;
  }
  return out;
}

void linear_blend_skin(std::span<const glm::dvec3> rest, const SkinWeights& weights, const std::vector<Rigid>& world,
                       std::span<glm::dvec3> out) {
  for (std::size_t v = 0; v < rest.size(); ++v) {
    glm::dvec3 x;
    for (int k = 0; k < 4; ++k) {
      const double w = weights.weights[v][k];
      if (w == 0) continue;
      const int j = weights.joints[v][k];
      x += (j < 0 ? rest[v] : world[j](rest[v])) * w;
    }
    out[v] = x;
  }
}

}  // namespace handrig
