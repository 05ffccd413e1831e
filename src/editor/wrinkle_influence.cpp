#include "editor/wrinkle_influence.h"

#include "editor/rig_lookup.h"
#include "rig/posing.h"

namespace handrig::editor {

std::vector<double> wrinkle_motion(const EditorState& state, const std::string& wrinkle, double test_degrees) {
  const Rig& rig = state.rig();
  const Wrinkle& w = rig.wrinkles[wrinkle_index_of(rig, wrinkle)];
  const int j = joint_index_of(rig.skeleton, w.joint);
  const int d = w.dof ? rig.skeleton.find_dof(j, *w.dof).value_or(0) : 0;
  const Dof& dof = rig.skeleton.joint(j).dofs[d];
  JointAngles angles = state.angles();
  const double now = angles[j][d];
  angles[j][d] = now + test_degrees <= dof.max ? now + test_degrees : now - test_degrees;
  const ControlPose pose = pose_control_points(rig, state.motions(), angles);
  std::vector<glm::dvec3> turned(state.skin().size());
  state.deformer().deform(rig, pose, turned);
  std::vector<double> out(turned.size());
  for (std::size_t v = 0; v < turned.size(); ++v) out[v] = glm::distance(turned[v], state.skin()[v]);
  return out;
}

}  // namespace handrig::editor
