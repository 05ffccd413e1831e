#include "rig/posing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "dffd/error.h"
#include "rig/rig_json.h"

namespace handrig {
namespace {

struct Claim {
  int wrinkle;
  int joint;
  PointMotion::Role role;
};

/// The joint nearest to `p` by its rest centre.
int nearest_joint(const Skeleton& skeleton, const glm::dvec3& p) {
  int best = 0;
  for (int j = 1; j < static_cast<int>(skeleton.size()); ++j)
    if (glm::distance(p, skeleton.joint(j).center) < glm::distance(p, skeleton.joint(best).center)) best = j;
  return best;
}

}  // namespace

PointMotions assign_point_motions(const Rig& rig) {
  const Skeleton& skeleton = rig.skeleton;
  std::unordered_map<int, int> index;
  for (std::size_t k = 0; k < rig.points.size(); ++k) index[rig.points[k].id] = static_cast<int>(k);

  std::vector<std::vector<Claim>> claims(rig.points.size());
  PointMotions out;
  out.motions.resize(rig.points.size());
  for (std::size_t w = 0; w < rig.wrinkles.size(); ++w) {
    const Wrinkle& wrinkle = rig.wrinkles[w];
    const int joint = *skeleton.find(wrinkle.joint);
    const auto claim = [&](int id, PointMotion::Role role) {
      claims[index.at(id)].push_back({static_cast<int>(w), joint, role});
    };
    for (const int id : wrinkle.wrinkle_points) claim(id, PointMotion::Role::Line);
    for (const int id : wrinkle.influenced_points) claim(id, PointMotion::Role::Full);
    if (wrinkle.inflation_point) {
      claim(*wrinkle.inflation_point, PointMotion::Role::Full);
      if (!wrinkle.inflation_curve.empty()) out.motions[index.at(*wrinkle.inflation_point)].inflation_wrinkle = static_cast<int>(w);
    }
  }

  const int root = skeleton.order().front();
  glm::dvec3 root_direction;  // from the root towards its children
  for (std::size_t j = 0; j < skeleton.size(); ++j)
    if (skeleton.joint(j).parent == root) root_direction += skeleton.joint(j).center - skeleton.joint(root).center;
  for (std::size_t k = 0; k < rig.points.size(); ++k) {
    PointMotion& motion = out.motions[k];
    const std::vector<Claim>& mine = claims[k];
    const int id = rig.points[k].id;
    if (mine.empty()) {
      // Still points below the root (the forearm) are expected; beyond it, nearer another joint, not.
      const glm::dvec3& p = rig.points[k].position;
      const int near = nearest_joint(skeleton, p);
      if (skeleton.joint(near).parent >= 0 && glm::dot(p - skeleton.joint(root).center, root_direction) > 0)
        out.warnings.push_back("control point " + std::to_string(id) + " is in no wrinkle, so it does not move, but it is nearer to joint " +
                               skeleton.joint(near).name + " than to the root");
      continue;
    }
    int depth = -1;
    for (const Claim& c : mine) depth = std::max(depth, skeleton.depth(c.joint));
    std::vector<int> joints;
    bool line = false;
    for (const Claim& c : mine) {
      if (skeleton.depth(c.joint) != depth) continue;
      if (std::find(joints.begin(), joints.end(), c.joint) == joints.end()) joints.push_back(c.joint);
    }
    // The line role wins at the first (in file order) of the deepest joints.
    for (const Claim& c : mine)
      if (c.joint == joints.front() && c.role == PointMotion::Role::Line) line = true;
    const int parent = skeleton.joint(joints.front()).parent;
    const bool siblings = std::all_of(joints.begin(), joints.end(), [&](int j) { return skeleton.joint(j).parent == parent; });
    if (joints.size() > 1 && !siblings) {
      std::string names;
      for (const int j : joints) names += (names.empty() ? "" : ", ") + skeleton.joint(j).name;
      out.warnings.push_back("control point " + std::to_string(id) + " is claimed by unrelated joints " + names + "; " +
                             skeleton.joint(joints.front()).name + " moves it");
      joints.erase(joints.begin() + 1, joints.end());
    }
    motion.role = line ? PointMotion::Role::Line : PointMotion::Role::Full;
    motion.joints = std::move(joints);
  }
  return out;
}

ResolvedPose resolve_pose(const Skeleton& skeleton, const PoseAngles& pose, const std::string& what) {
  ResolvedPose out{skeleton.rest_angles(), {}};
  for (const auto& [joint_name, dofs] : pose) {
    const std::optional<int> j = skeleton.find(joint_name);
    if (!j) throw InputError(what + ": the skeleton has no joint \"" + joint_name + "\"");
    for (const auto& [dof_name, angle] : dofs) {
      const std::optional<int> d = skeleton.find_dof(*j, dof_name);
      if (!d) throw InputError(what + ": joint " + joint_name + " has no DOF \"" + dof_name + "\"");
      if (!std::isfinite(angle)) throw InputError(what + ": " + joint_name + "." + dof_name + " is not a finite angle");
      const Dof& dof = skeleton.joint(*j).dofs[*d];
      const double clamped = std::clamp(angle, dof.min, dof.max);
      if (clamped != angle)
        out.clamped.push_back(joint_name + "." + dof_name + ": " + format_number(angle, 6) + " clamped to " + format_number(clamped, 6));
      out.angles[*j][*d] = clamped;
    }
  }
  return out;
}

Rigid point_transform(const Skeleton& skeleton, const PointMotion& m, const JointAngles& angles,
                      const std::vector<Rigid>& world) {
  if (m.role == PointMotion::Role::Still) return {};
  const int first = m.joints.front();
  if (m.role == PointMotion::Role::Full && m.joints.size() == 1) return world[first];
  Joint joint = skeleton.joint(first);
  std::array<double, 2> a = angles[first];
  if (m.joints.size() > 1) {
    // Sibling joints sharing a point: their mean centre, axes and angles.
    std::size_t dofs = 2;
    for (const int j : m.joints) dofs = std::min(dofs, skeleton.joint(j).dofs.size());
    joint.dofs.resize(dofs);
    joint.center = {};
    a = {0, 0};
    for (std::size_t d = 0; d < dofs; ++d) joint.dofs[d].axis = {};
    for (const int j : m.joints) {
      joint.center += skeleton.joint(j).center;
      for (std::size_t d = 0; d < dofs; ++d) {
        joint.dofs[d].axis += skeleton.joint(j).dofs[d].axis;
        a[d] += angles[j][d];
      }
    }
    const double n = static_cast<double>(m.joints.size());
    joint.center = joint.center * (1.0 / n);
    for (std::size_t d = 0; d < dofs; ++d) {
      joint.dofs[d].axis = glm::normalize(joint.dofs[d].axis);
      a[d] /= n;
    }
  }
  const double fraction = m.role == PointMotion::Role::Line ? 0.5 : 1.0;
  const Rigid local = rotation_about(joint.center, joint_rotation(joint, a, fraction));
  return joint.parent < 0 ? local : world[joint.parent] * local;
}

ControlPose pose_control_points(const Rig& rig, const PointMotions& motions, const JointAngles& angles) {
  const std::vector<Rigid> world = forward_kinematics(rig.skeleton, angles);
  ControlPose pose;
  const std::size_t n = rig.points.size();
  pose.positions.resize(n);
  pose.jacobians.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Rigid t = point_transform(rig.skeleton, motions.motions[k], angles, world);
    pose.positions[k] = t(rig.points[k].position);
    pose.jacobians[k] = t.rotation;
  }
  pose.weights = pose_weights(rig, motions, angles);
  return pose;
}

std::vector<double> pose_weights(const Rig& rig, const PointMotions& motions, const JointAngles& angles) {
  std::vector<double> weights(rig.points.size());
  for (std::size_t k = 0; k < weights.size(); ++k) {
    const PointMotion& m = motions.motions[k];
    weights[k] = rig.points[k].weight;
    if (m.inflation_wrinkle >= 0) {
      const Wrinkle& w = rig.wrinkles[m.inflation_wrinkle];
      const int j = *rig.skeleton.find(w.joint);
      const int d = w.dof ? *rig.skeleton.find_dof(j, *w.dof) : 0;
      weights[k] = evaluate_curve(w.inflation_curve, angles[j][d]);
    }
  }
  return weights;
}

}  // namespace handrig
