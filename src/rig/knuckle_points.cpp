#include "rig/knuckle_points.h"

namespace handrig {

std::vector<KnucklePoint> knuckle_points(std::span<const glm::dvec3> rest, const Skeleton& skeleton, const BoneLayout& bones,
                                         double reach) {
  std::vector<KnucklePoint> out;
  for (int j = 0; j < static_cast<int>(skeleton.size()); ++j) {
    const Joint& joint = skeleton.joint(j);
    if (!joint.name.ends_with("_mcp") || joint.dofs.empty() || joint.parent < 0) continue;
    const glm::dvec3 d = bone_direction(skeleton, bones, j);
    const glm::dvec3 back = -glm::normalize(glm::cross(joint.dofs[0].axis, d));
    const double length = glm::distance(bones.tips[j], joint.center);
    double skin = 0;
    for (std::size_t v = 0; v < rest.size(); ++v) {
      if (bones.owner[v] != j && bones.owner[v] != joint.parent) continue;
      const glm::dvec3 r = rest[v] - joint.center;
      const double along = glm::dot(r, back);
      if (along > skin && glm::length(r - back * along) < 0.25 * length) skin = along;
    }
    if (skin > 0) out.push_back({j, joint.center + back * (reach * skin), joint.center + back * skin});
  }
  return out;
}

}  // namespace handrig
