#include "rig/rig_deformer.h"

namespace handrig {
namespace {

DffdOptions with_threads(DffdOptions options, int threads) {
  options.threads = threads;
  return options;
}

}  // namespace

RigDeformer::RigDeformer(Rig rig, std::span<const glm::dvec3> rest_vertices, int threads, PoseEvaluation evaluation)
    : rig_(std::move(rig)),
      motions_(assign_point_motions(rig_)),
      deformer_(rest_vertices, rig_.control_points(), with_threads(rig_.dffd, threads)),
      groups_(group_points(motions_)),
      weld_(weld_equal_positions(rest_vertices)) {
  if (evaluation == PoseEvaluation::Grouped)
    grouped_.emplace(deformer_, groups_.group_of_point, static_cast<int>(groups_.motion.size()));
}

ControlPose RigDeformer::control_pose(const JointAngles& angles) const {
  return pose_control_points(rig_, motions_, angles);
}

void RigDeformer::pose(const JointAngles& angles, std::span<glm::dvec3> out) const {
  if (grouped_)
    grouped_->deform(deformer_, group_motions(rig_.skeleton, groups_, angles), pose_weights(rig_, motions_, angles), out);
  else
    deformer_.deform(control_pose(angles), out);
  close_seams(weld_, out);
}

std::vector<glm::dvec3> RigDeformer::pose(const JointAngles& angles) const {
  std::vector<glm::dvec3> out(deformer_.vertex_count());
  pose(angles, out);
  return out;
}

}  // namespace handrig
