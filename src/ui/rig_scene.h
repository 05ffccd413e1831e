#pragma once
// The picture of a rig: a render::Scene built from the rig, its rest mesh and one posed frame
// (skin, control points, joint centres), a selection and the layers to show. The window calls
// build_rig_scene every frame, `handrig render` once; it refills the Scene it is given in place, so
// once its vectors have grown to the rig's size a frame allocates nothing.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dffd/deformer.h"
#include "mesh/mesh.h"
#include "render/scene.h"
#include "rig/rig.h"

namespace handrig::ui {

/// Which layers to draw (the items of `handrig render --show`).
struct RigLayers {
  bool skin = true;
  bool wireframe = false;
  bool controls = false;  ///< control points as spheres coloured by kind
  bool wrinkles = false;  ///< wrinkle lines with their axis points marked
  bool skeleton = false;  ///< bones and joints
  bool cage = false;      ///< the DFFD cage's corners and edges (RigFrameView::cage)
  /// Control points in no wrinkle (not on its line, in its influenced set or its inflation point)
  /// ringed in the warning colour; with `controls` off, only those points are drawn.
  bool unassigned = false;
  bool xray = false;      ///< translucent skin: overlays inside and behind it stay visible
  bool texture = false;   ///< the base-colour texture on the skin (render::Skin::texture, the mesh's uvs)
  /// Colour the skin by this control point's region of influence (the heat values given to
  /// build_rig_scene); nullopt: the skin's own material.
  std::optional<int> heat_point;
  /// Only the control points of the selected wrinkle (RigSelection::wrinkle): its line, its
  /// influenced set, its inflation point; all points when no wrinkle is selected.
  bool only_selected_wrinkle = false;
  /// Colour the skin by the heat values given (e.g. a wrinkle's motion) without a heat point.
  bool heat_values = false;
};

/// What is highlighted: control point ids, one wrinkle and one joint by name (as
/// editor::Selection holds them). Names or ids the rig does not have highlight nothing.
struct RigSelection {
  std::vector<int> points;
  std::optional<std::string> wrinkle;
  std::optional<std::string> joint;
};

/// Overlay sizes in mesh units, as fractions of the rest mesh's bounding-box diagonal, so that
/// a finger and a whole hand both look right.
struct OverlaySizes {
  double point_radius;    ///< a control point of weight 1
  double line_radius;     ///< a wrinkle line's tube
  double marker_radius;   ///< a wrinkle's axis points
  double joint_radius;    ///< a skeleton joint (bones taper from it)
  double cage_radius;     ///< the cage's edges (its corners are 2.5x as large)
  /// The sizes for a mesh whose bounding-box diagonal is `diagonal` (> 0, mesh units).
  static OverlaySizes for_diagonal(double diagonal);
};

/// One posed frame of a rig, in the rig's orders. Spans must outlive the call only.
struct RigFrameView {
  std::span<const glm::dvec3> skin;             ///< V posed skin vertices (RigDeformer::pose)
  std::span<const glm::dvec3> point_positions;  ///< P posed control points, Rig::points order
  /// P current weights (ControlPose::weights: inflation points follow their curves); empty: the
  /// rig's own weights.
  std::span<const double> point_weights;
  std::span<const glm::dvec3> joint_centres;  ///< J posed joint centres (posed_joint_centres)
  /// V values in [0, 1] for the heat layer (heat_of_control); empty: no heat map.
  std::span<const float> heat;
  /// The DFFD cage's 8 corners (Deformer::nodes() before cage_count(), as control_set.h orders
  /// them: bit 0 of the index is x, bit 1 y, bit 2 z); empty: the rig has no cage.
  std::span<const glm::dvec3> cage;
  /// Change counters handed to render::Skin (scene.h): bump `topology_version` when the rest
  /// mesh's triangles change, `positions_version` when the skin or the heat values do. 0 means
  /// "unknown": the renderer re-uploads every frame.
  std::uint64_t topology_version = 0;
  std::uint64_t positions_version = 0;
  /// Optional: the skin differs from that of positions version `changed_since` only at the
  /// vertices `changed` (ascending), the heat values not at all; a scene holding that version
  /// copies only those and hands the hint on (render::Skin::changed_since). 0: no hint.
  std::uint64_t changed_since = 0;
  std::span<const std::uint32_t> changed;
};

/// Refills `scene` with the rig's picture: the skin (triangles copied only when
/// `frame.topology_version` is 0 or differs from the scene's, positions and heat only when
/// `frame.positions_version` is 0 or differs), control points as spheres of
/// their kind (an inflation point's radius grows with the cube root of its current weight),
/// each wrinkle with points as a polyline through them (closed or open, its axis points marked),
/// the skeleton as joints and bones, the cage's corners and its 12 edges, control points in no
/// wrinkle flagged, the selection highlighted, the display flags set from
/// `layers`. Layers that are off leave their lists empty. The grid and background keep the
/// scene's settings. Sizes come from `sizes` (OverlaySizes::for_diagonal of the rest mesh).
/// Throws std::invalid_argument when the frame's sizes do not match the rig and mesh.
void build_rig_scene(const Rig& rig, const Mesh& rest_mesh, const RigFrameView& frame, const RigSelection& selection,
                     const RigLayers& layers, const OverlaySizes& sizes, render::Scene& scene);

/// The cage corners of a frozen DFFD (its first cage_count() nodes), for RigFrameView::cage.
std::span<const glm::dvec3> cage_of(const Deformer& deformer);

/// Whether each control point (Rig::points order) is in no wrinkle: on no wrinkle's line, in no
/// influenced set, no wrinkle's inflation point. `out` is resized to P.
void points_in_no_wrinkle(const Rig& rig, std::vector<bool>& out);

/// Posed joint centres: `out[j]` = T_j(c_j), where `world` = forward_kinematics(skeleton, angles)
/// (J entries) and c_j are the rest centres. `out` is resized to J.
void posed_joint_centres(const Skeleton& skeleton, std::span<const Rigid> world, std::vector<glm::dvec3>& out);

}  // namespace handrig::ui
