#include "editor/point_digits.h"

#include <algorithm>

#include "editor/joint_segments.h"
#include "editor/rig_lookup.h"

namespace handrig::editor {

std::optional<int> joint_digit(const Skeleton& skeleton, int j) {
  if (skeleton.joint(j).parent < 0) return std::nullopt;
  while (skeleton.joint(skeleton.joint(j).parent).parent >= 0) j = skeleton.joint(j).parent;
  return j;
}

std::optional<int> point_digit(const Rig& rig, int id) {
  const RigPoint& point = rig.points[point_index_of(rig, id)];
  const std::optional<int> joint = segment_joint(rig.skeleton, point.position);
  if (!joint) return std::nullopt;
  return joint_digit(rig.skeleton, *joint);
}

std::vector<std::string> digits_of_points(const Rig& rig, const std::vector<int>& ids) {
  std::vector<int> digits;
  for (const int id : ids)
    if (const auto d = point_digit(rig, id); d && std::find(digits.begin(), digits.end(), *d) == digits.end()) digits.push_back(*d);
  std::sort(digits.begin(), digits.end());
  std::vector<std::string> names;
  for (const int d : digits) names.push_back(rig.skeleton.joint(d).name);
  return names;
}

std::vector<int> points_of_digit(const Rig& rig, const std::vector<int>& ids, std::optional<int> digit) {
  std::vector<int> kept;
  for (const int id : ids)
    if (point_digit(rig, id) == digit) kept.push_back(id);
  return kept;
}

}  // namespace handrig::editor
