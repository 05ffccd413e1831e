#pragma once
// The hand's skeleton (DESIGN.md §3): a tree of joints, each with one or two rotational degrees of
// freedom about axes given in rest world space, and forward kinematics.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rig/rigid.h"

namespace handrig {

/// One rotational degree of freedom: a unit axis in rest world space and limits in degrees.
struct Dof {
  std::string name;  ///< e.g. "flex", "abduct"
  glm::dvec3 axis;         ///< unit length
  double min = -180;  ///< degrees
  double max = 180;   ///< degrees
  friend bool operator==(const Dof&, const Dof&) = default;
};

struct Joint {
  std::string name;
  int parent = -1;       ///< index in Skeleton::joints, -1 for a root
  glm::dvec3 center;           ///< rest centre, mesh units
  std::vector<Dof> dofs;  ///< one or two
  /// The joint's name in the mesh file its skeleton came from (a glTF node, an FBX bone), which
  /// exports give back; empty when it came from no such file.
  std::string source_name;
  friend bool operator==(const Joint&, const Joint&) = default;
};

/// Angles in degrees, one array per joint (index as Skeleton::joints), one entry per DOF; entries
/// past a joint's DOF count are 0.
using JointAngles = std::vector<std::array<double, 2>>;

/// A joint tree. Joints keep the order they were given in (files round-trip); `order()` lists
/// parents before children.
class Skeleton {
 public:
  Skeleton() = default;
  /// Throws InputError on a duplicate name, a parent out of range, a cycle, a joint with no or
  /// more than two DOFs, a non-unit axis or min > max. (The file readers check first, naming
  /// the place in the file; this is the model's own guarantee.)
  explicit Skeleton(std::vector<Joint> joints);

  const std::vector<Joint>& joints() const { return joints_; }
  std::size_t size() const { return joints_.size(); }
  const Joint& joint(int j) const { return joints_[j]; }
  /// Index of the joint called `name`, if any.
  std::optional<int> find(const std::string& name) const;
  /// Index of DOF `dof` of joint `j`, if any.
  std::optional<int> find_dof(int j, const std::string& dof) const;
  /// Joints with parents before children.
  const std::vector<int>& order() const { return order_; }
  /// 0 for a root, parent's depth + 1 otherwise.
  int depth(int j) const { return depth_[j]; }
  /// True when `ancestor` is `j` or above it.
  bool is_ancestor(int ancestor, int j) const;

  /// All angles 0.
  JointAngles rest_angles() const { return JointAngles(joints_.size(), {0.0, 0.0}); }

  /// Changes a joint's rest centre or DOF axes (skeleton fitting, the editor); keeps the tree.
  void set_center(int j, const glm::dvec3& center) { joints_[j].center = center; }
  void set_axis(int j, int dof, const glm::dvec3& unit_axis) { joints_[j].dofs[dof].axis = unit_axis; }
  /// Records the joint's name in its source file (the import).
  void set_source_name(int j, std::string name) { joints_[j].source_name = std::move(name); }

  friend bool operator==(const Skeleton& a, const Skeleton& b) { return a.joints_ == b.joints_; }

 private:
  std::vector<Joint> joints_;
  std::vector<int> order_;
  std::vector<int> depth_;
};

/// Joint j's local rotation for `angles` scaled by `fraction`:
/// R(ax_0, f a_0) R(ax_1, f a_1) — the second DOF is applied first; composed as glm::dquat
/// (glm::angleAxis about the unit DOF axes), returned as a matrix.
glm::dmat3 joint_rotation(const Joint& joint, const std::array<double, 2>& angles, double fraction = 1.0);

/// World transforms T_j = T_parent(j) o Rot(c_j; R_j), one per joint.
std::vector<Rigid> forward_kinematics(const Skeleton& skeleton, const JointAngles& angles);

}  // namespace handrig
