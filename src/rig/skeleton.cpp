#include "rig/skeleton.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <glm/gtc/quaternion.hpp>

#include "dffd/error.h"

namespace handrig {

Skeleton::Skeleton(std::vector<Joint> joints) : joints_(std::move(joints)) {
  const int n = static_cast<int>(joints_.size());
  std::unordered_map<std::string, int> names;
  std::vector<std::vector<int>> children(n);
  std::vector<int> roots;
  for (int j = 0; j < n; ++j) {
    const Joint& joint = joints_[j];
    if (!names.emplace(joint.name, j).second) throw InputError("skeleton: two joints are called \"" + joint.name + "\"");
    if (joint.dofs.empty() || joint.dofs.size() > 2)
      throw InputError("skeleton: joint \"" + joint.name + "\" has " + std::to_string(joint.dofs.size()) +
                       " degrees of freedom; a joint has one or two");
    for (const Dof& dof : joint.dofs) {
      if (!(std::abs(glm::length(dof.axis) - 1) < 1e-9))
        throw InputError("skeleton: joint \"" + joint.name + "\" DOF \"" + dof.name + "\": the axis is not a unit vector");
      if (!(dof.min <= dof.max))
        throw InputError("skeleton: joint \"" + joint.name + "\" DOF \"" + dof.name + "\": min is above max");
    }
    if (joint.parent < -1 || joint.parent >= n)
      throw InputError("skeleton: joint \"" + joint.name + "\": parent index out of range");
    (joint.parent < 0 ? roots : children[joint.parent]).push_back(j);
  }
  depth_.assign(n, 0);
  std::vector<int> stack(roots.rbegin(), roots.rend());
  while (!stack.empty()) {
    const int j = stack.back();
    stack.pop_back();
    order_.push_back(j);
    for (auto c = children[j].rbegin(); c != children[j].rend(); ++c) {
      depth_[*c] = depth_[j] + 1;
      stack.push_back(*c);
    }
  }
  if (static_cast<int>(order_.size()) != n) {
    for (int j = 0; j < n; ++j)
      if (std::find(order_.begin(), order_.end(), j) == order_.end())
        throw InputError("skeleton: joint \"" + joints_[j].name + "\" is in a cycle of parents");
  }
}

std::optional<int> Skeleton::find(const std::string& name) const {
  for (std::size_t j = 0; j < joints_.size(); ++j)
    if (joints_[j].name == name) return static_cast<int>(j);
  return std::nullopt;
}

std::optional<int> Skeleton::find_dof(int j, const std::string& dof) const {
  const auto& dofs = joints_[j].dofs;
  for (std::size_t d = 0; d < dofs.size(); ++d)
    if (dofs[d].name == dof) return static_cast<int>(d);
  return std::nullopt;
}

bool Skeleton::is_ancestor(int ancestor, int j) const {
  for (; j >= 0; j = joints_[j].parent)
    if (j == ancestor) return true;
  return false;
}

glm::dmat3 joint_rotation(const Joint& joint, const std::array<double, 2>& angles, double fraction) {
  glm::dquat q = glm::angleAxis(glm::radians(fraction * angles[0]), joint.dofs[0].axis);
  if (joint.dofs.size() > 1) q = q * glm::angleAxis(glm::radians(fraction * angles[1]), joint.dofs[1].axis);
  return glm::mat3_cast(q);
}

std::vector<Rigid> forward_kinematics(const Skeleton& skeleton, const JointAngles& angles) {
  std::vector<Rigid> world(skeleton.size());
  for (const int j : skeleton.order()) {
    const Joint& joint = skeleton.joint(j);
    const Rigid local = rotation_about(joint.center, joint_rotation(joint, angles[j]));
    world[j] = joint.parent < 0 ? local : world[joint.parent] * local;
  }
  return world;
}

}  // namespace handrig
