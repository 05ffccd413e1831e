#include "editor/joint_segments.h"

#include <algorithm>
#include <limits>

namespace handrig::editor {
namespace {

/// A bone of joint `joint`: from `start` along unit `direction` for `length` (infinite for a ray).
struct Bone {
  int joint;
  glm::dvec3 start;
  glm::dvec3 direction;
  double length;
};

std::vector<Bone> bones_of(const Skeleton& skeleton) {
  std::vector<Bone> bones;
  const int n = static_cast<int>(skeleton.size());
  std::vector<bool> has_child(n, false);
  for (int c = 0; c < n; ++c) {
    const int j = skeleton.joint(c).parent;
    if (j < 0) continue;
    has_child[j] = true;
    const glm::dvec3 d = skeleton.joint(c).center - skeleton.joint(j).center;
    if (glm::length(d) > 0) bones.push_back({j, skeleton.joint(j).center, glm::normalize(d), glm::length(d)});
  }
  for (int j = 0; j < n; ++j) {
    const int parent = skeleton.joint(j).parent;
    if (has_child[j] || parent < 0) continue;
    const glm::dvec3 d = skeleton.joint(j).center - skeleton.joint(parent).center;
    if (glm::length(d) > 0) bones.push_back({j, skeleton.joint(j).center, glm::normalize(d), std::numeric_limits<double>::infinity()});
  }
  return bones;
}

}  // namespace

std::optional<int> segment_joint(const Skeleton& skeleton, const glm::dvec3& p) {
  const std::vector<Bone> bones = bones_of(skeleton);
  if (bones.empty()) return skeleton.size() == 1 ? std::optional<int>(0) : std::nullopt;
  const Bone* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  double best_t = 0;
  for (const Bone& bone : bones) {
    const double t = glm::dot(p - bone.start, bone.direction);
    const double d = glm::distance(p, bone.start + bone.direction * std::clamp(t, 0.0, bone.length));
    const bool deeper = best && skeleton.depth(bone.joint) > skeleton.depth(best->joint);
    if (d < best_distance || (d == best_distance && deeper)) {
      best = &bone;
      best_distance = d;
      best_t = t;
    }
  }
  if (skeleton.joint(best->joint).parent < 0 && best_t < 0) return std::nullopt;
  return best->joint;
}

}  // namespace handrig::editor
