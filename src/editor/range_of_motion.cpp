#include "editor/range_of_motion.h"

#include "editor/joint_segments.h"

namespace handrig::editor {
namespace {

glm::dvec3 face_normal(const std::vector<glm::dvec3>& p, const std::array<int, 3>& t) { return glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]); }

}  // namespace

std::vector<int> face_joints(const Mesh& mesh, const Skeleton& skeleton) {
  std::vector<int> joints;
  for (const auto& t : mesh.triangles) {
    const glm::dvec3 c = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
    joints.push_back(segment_joint(skeleton, c).value_or(-1));
  }
  return joints;
}

int turned_over_faces(const Mesh& mesh, const Skeleton& skeleton, const std::vector<int>& face_joint, const JointAngles& angles,
                      const std::vector<glm::dvec3>& posed) {
  const std::vector<Rigid> world = forward_kinematics(skeleton, angles);
  int count = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    glm::dvec3 expected = face_normal(mesh.positions, t);
    if (face_joint[f] >= 0) expected = world[face_joint[f]].rotation * expected;
    count += glm::dot(face_normal(posed, t), expected) < 0;
  }
  return count;
}

std::vector<MotionStep> range_of_motion(const Mesh& mesh, const RigDeformer& rig, int steps, const std::function<void(double)>& progress) {
  const Skeleton& skeleton = rig.rig().skeleton;
  const std::vector<int> face_joint = face_joints(mesh, skeleton);
  std::vector<MotionStep> out;
  std::size_t dofs = 0, done = 0;
  for (std::size_t j = 0; j < skeleton.size(); ++j) dofs += skeleton.joint(static_cast<int>(j)).dofs.size();
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const Joint& joint = skeleton.joint(static_cast<int>(j));
    for (std::size_t d = 0; d < joint.dofs.size(); ++d) {
      const Dof& dof = joint.dofs[d];
      for (int s = 0; s <= steps; ++s) {
        MotionStep step{joint.name, dof.name, dof.min + (dof.max - dof.min) * s / steps, skeleton.rest_angles(), 0};
        step.angles[j][d] = step.angle;
        step.turned_over = turned_over_faces(mesh, skeleton, face_joint, step.angles, rig.pose(step.angles));
        out.push_back(std::move(step));
      }
      if (progress) progress(static_cast<double>(++done) / dofs);
    }
  }
  return out;
}

}  // namespace handrig::editor
