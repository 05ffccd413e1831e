#include "rig/point_groups.h"

#include <map>
#include <utility>

namespace handrig {

PointGroups group_points(const PointMotions& motions) {
  PointGroups out;
  std::map<std::pair<PointMotion::Role, std::vector<int>>, int> index;
  for (const PointMotion& m : motions.motions) {
    // A still point's joints do not matter: it never moves.
    auto key = std::pair{m.role, m.role == PointMotion::Role::Still ? std::vector<int>{} : m.joints};
    const auto [at, inserted] = index.emplace(std::move(key), static_cast<int>(out.motion.size()));
    if (inserted) {
      PointMotion shared = m;
      shared.inflation_wrinkle = -1;
      out.motion.push_back(std::move(shared));
    }
    out.group_of_point.push_back(at->second);
  }
  return out;
}

std::vector<GroupMotion> group_motions(const Skeleton& skeleton, const PointGroups& groups, const JointAngles& angles) {
  const std::vector<Rigid> world = forward_kinematics(skeleton, angles);
  std::vector<GroupMotion> out;
  out.reserve(groups.motion.size());
  for (const PointMotion& m : groups.motion) {
    const Rigid t = point_transform(skeleton, m, angles, world);
    out.push_back({t.rotation, t.translation});
  }
  return out;
}

}  // namespace handrig
