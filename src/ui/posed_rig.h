#pragma once
// A rig posed once, with everything its picture needs, owned: for `handrig render`, the script
// runner's screenshots and the render tests (the window keeps its own buffers and calls
// build_rig_scene directly).
#include <optional>
#include <vector>

#include "render/scene.h"
#include "rig/rig_deformer.h"
#include "ui/rig_scene.h"

namespace handrig::ui {

/// One pose of a rig: what RigFrameView looks at.
struct PosedRig {
  std::vector<glm::dvec3> skin;           ///< V posed skin vertices
  ControlPose controls;             ///< P control points (positions, Jacobians, weights), Rig::points order
  std::vector<glm::dvec3> joint_centres;  ///< J posed joint centres
  std::vector<float> heat;          ///< V values in [0, 1], or empty when no heat was asked for
  std::vector<glm::dvec3> cage;           ///< the DFFD cage's corners (they never move), empty without a cage

  /// The frame as build_rig_scene takes it, with versions 0 ("unknown"): a renderer that drew
  /// other scenes before re-uploads this one whole.
  RigFrameView view() const;
};

/// Poses `rig` for `angles` (clamped already, e.g. resolve_pose): the skin through DFFD, the control
/// points, the joints by forward kinematics, the cage's corners, and the heat of control point `heat_point` if given
/// (throws InputError when the rig has no point with that id).
PosedRig pose_rig(const RigDeformer& rig, const JointAngles& angles, std::optional<int> heat_point = std::nullopt);

/// The picture of `posed` (build_rig_scene into a fresh Scene, overlay sizes from `rest_mesh`).
render::Scene rig_scene(const RigDeformer& rig, const Mesh& rest_mesh, const PosedRig& posed,
                        const RigLayers& layers, const RigSelection& selection = {});

}  // namespace handrig::ui
