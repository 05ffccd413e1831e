#pragma once
// The rotation gizmo of the Pose tool: one ring per DOF of the selected joint, around its posed
// centre, in the plane normal to the DOF's posed axis; dragging a ring turns that DOF by the
// angle the cursor sweeps about the axis. Geometry only (no GL): the window draws the rings and
// hit-tests them with these functions. World units are mesh units, angles degrees, pixels as
// view/projection.h has them.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "editor/editor_state.h"
#include "view/camera.h"
#include "view/projection.h"

namespace handrig::editor {

/// One DOF's ring: the point at angle t (degrees) is center + radius * frame * R(local_axis, t) *
/// zero, where `frame` is the rotation the DOF's axis rides on (the parent's, then the first DOF's
/// for the second), so the point at the DOF's current angle lies towards the joint's child.
struct GizmoRing {
  int joint = 0;
  int dof = 0;
  glm::dvec3 center;      ///< posed joint centre
  glm::dvec3 axis;        ///< unit, the DOF's axis as posed (world)
  glm::dmat3 frame;       ///< world rotation of the DOF's rest frame
  glm::dvec3 local_axis;  ///< unit, the DOF's rest axis
  glm::dvec3 zero;        ///< unit, rest direction of angle 0, normal to local_axis
  double radius = 1;      ///< mesh units
  double angle = 0;       ///< the DOF's current angle
  double min = 0, max = 0;  ///< its limits
  /// The world point of the ring at `degrees`.
  glm::dvec3 at(double degrees) const;
};

/// The rings of joint `joint` (one per DOF, the second one larger) for the state's pose; radii
/// are fractions of the rest mesh's bounding-box diagonal, so any hand size looks alike.
std::vector<GizmoRing> joint_rings(const EditorState& state, int joint);

/// The index into `rings` of the ring whose projected circle passes within `radius_px` of
/// `pixel` (the nearest one), or nullopt.
std::optional<std::size_t> ring_at(const std::vector<GizmoRing>& rings, const view::Camera& camera,
                                   const view::Viewport& viewport, view::Pixel pixel, double radius_px = 7);

/// A drag of one ring: the DOF's angle follows the angle the cursor sweeps about the ring's axis
/// (where the cursor's ray meets the ring's plane), summed move by move so that several turns
/// add up; when the ring is seen nearly edge-on the cursor's motion along the ring's projected
/// tangent at the grabbed point counts instead (half a degree per pixel). The result is not
/// clamped (the set_joint_angle command clamps to the limits).
class RingDrag {
 public:
  RingDrag(const GizmoRing& ring, const view::Camera& camera, const view::Viewport& viewport, view::Pixel start);
  /// The angle (degrees) for the cursor at `pixel`.
  double angle_at(view::Pixel pixel);
  const GizmoRing& ring() const { return ring_; }

 private:
  std::optional<glm::dvec3> on_plane(view::Pixel pixel) const;

  GizmoRing ring_;
  view::Camera camera_;
  view::Viewport viewport_;
  bool edge_on_ = false;
  glm::dvec2 tangent_px_{0, -1};  // unit screen direction of a positive turn (edge-on rings)
  view::Pixel last_;
  std::optional<glm::dvec3> last_hit_;
  double angle_ = 0;
};

}  // namespace handrig::editor
