#pragma once
// The range-of-motion check: each DOF of each joint turned alone from its lower to its upper limit
// (the others at rest), the skin measured at every step by the faces turned over: a face whose
// posed normal points against its rest normal turned by the rotation of the joint whose segment
// holds it (joint_segments.h; the forearm's faces by none) has folded through itself. The worst
// steps are where the rig needs work.
#include <functional>
#include <string>
#include <vector>

#include "rig/rig_deformer.h"
#include "mesh/mesh.h"

namespace handrig::editor {

struct MotionStep {
  std::string joint, dof;
  double angle = 0;       ///< degrees
  JointAngles angles;     ///< the whole pose of the step
  int turned_over = 0;    ///< faces turned over
};

/// `steps` + 1 angles per DOF, evenly from min to max (steps >= 1), in skeleton order.
/// `rig` is frozen over `mesh` (its rest mesh). `progress(fraction)` is called after each DOF.
std::vector<MotionStep> range_of_motion(const Mesh& mesh, const RigDeformer& rig, int steps,
                                        const std::function<void(double)>& progress = {});

/// Faces of `posed` turned over against the rest normals turned by their joints' rotations.
int turned_over_faces(const Mesh& mesh, const Skeleton& skeleton, const std::vector<int>& face_joint, const JointAngles& angles,
                      const std::vector<glm::dvec3>& posed);
/// Per face of the mesh, the joint whose segment holds its centroid (-1: none).
std::vector<int> face_joints(const Mesh& mesh, const Skeleton& skeleton);

}  // namespace handrig::editor
