#include "ui/posed_rig.h"

#include "ui/heat_map.h"
#include "view/camera.h"

namespace handrig::ui {

RigFrameView PosedRig::view() const {
  return {.skin = skin,
          .point_positions = controls.positions,
          .point_weights = controls.weights,
          .joint_centres = joint_centres,
          .heat = heat,
          .cage = cage,
          .topology_version = 0,
          .positions_version = 0};
}

PosedRig pose_rig(const RigDeformer& rig, const JointAngles& angles, std::optional<int> heat_point) {
  PosedRig posed;
  posed.skin = rig.pose(angles);
  posed.controls = rig.control_pose(angles);
  posed_joint_centres(rig.rig().skeleton, forward_kinematics(rig.rig().skeleton, angles), posed.joint_centres);
  if (heat_point) posed.heat = rig_point_heat(rig, *heat_point);
  const auto cage = cage_of(rig.deformer());
  posed.cage.assign(cage.begin(), cage.end());
  return posed;
}

render::Scene rig_scene(const RigDeformer& rig, const Mesh& rest_mesh, const PosedRig& posed, const RigLayers& layers,
                        const RigSelection& selection) {
  render::Scene scene;
  const OverlaySizes sizes = OverlaySizes::for_diagonal(view::bounds_of(rest_mesh.positions).diagonal());
  build_rig_scene(rig.rig(), rest_mesh, posed.view(), selection, layers, sizes, scene);
  return scene;
}

}  // namespace handrig::ui
