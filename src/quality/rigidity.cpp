#include "quality/rigidity.h"

#include <algorithm>

#include "quality/web_crotches.h"

namespace handrig::quality {

bool bent(const JointAngles& angles, int j) { return angles[j][0] != 0 || angles[j][1] != 0; }

std::vector<int> carried_segments(const Skeleton& skeleton, const JointAngles& angles) {
  std::vector<int> out;
  for (const int j : skeleton.order()) {
    if (bent(angles, j)) continue;
    const int parent = skeleton.joint(j).parent;
    int a = parent;
    while (a >= 0 && !bent(angles, a)) a = skeleton.joint(a).parent;
    if (a >= 0) out.push_back(j);
  }
  return out;
}

RigidityError rigidity_error(std::span<const glm::dvec3> rest, std::span<const glm::dvec3> posed, const BoneLayout& bones,
                             const std::vector<int>& carried, const std::vector<Rigid>& world) {
  RigidityError worst;
  for (std::size_t v = 0; v < rest.size(); ++v) {
    const int j = bones.owner[v];
    if (j < 0 || std::find(carried.begin(), carried.end(), j) == carried.end()) continue;
    if (!(along_bone(bones, j, rest[v]) > 0.5)) continue;
    ++worst.measured;
    const double d = glm::distance(posed[v], world[j](rest[v]));
    if (worst.vertex < 0 || d > worst.distance) worst.distance = d, worst.vertex = static_cast<int>(v), worst.joint = j;
  }
  return worst;
}

}  // namespace handrig::quality
