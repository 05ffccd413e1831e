#pragma once
// The orbit camera shared by the renderer and the editor, and the named views that frame a box.
//
// World conventions (those of the hand meshes): units cm, fingers along +y, palm facing -z, back
// of the hand facing +z, thumb on -x. View space is right-handed with the camera looking down -z,
// +x to the right of the image and +y up (OpenGL's convention).
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "dffd/box3.h"

namespace handrig::view {

/// An orbit camera: the eye sits on a sphere of radius `distance` around `target`. The direction
/// from the target to the eye is (cos(pitch) sin(yaw), sin(pitch), cos(pitch) cos(yaw)): yaw 0,
/// pitch 0 puts the eye on +z (looking at the back of the hand), yaw 90 on +x, pitch 90 straight
/// above on +y. The image's right axis is (cos(yaw), 0, -sin(yaw)), whatever the pitch, so the
/// camera stays well defined looking straight up or down. The basis is the orientation quaternion
/// (turn by yaw about +y after -pitch about +x) applied to view space's axes.
struct Camera {
  glm::dvec3 target;               ///< orbit centre, cm
  double distance = 40;      ///< eye to target, cm, > 0
  double yaw_deg = 0;        ///< about +y, degrees
  double pitch_deg = 0;      ///< elevation, degrees, in [-90, 90]
  double fov_y_deg = 30;     ///< vertical field of view, degrees, in (0, 180)
  double near_plane = 0.1;   ///< distance of the near clipping plane from the eye, cm, > 0
  double far_plane = 1000;   ///< distance of the far clipping plane, cm, > near_plane
  /// Parallel projection: the image shows 2 distance tan(fov_y / 2) cm from top to bottom (what the
  /// perspective shows at the target's depth), whatever the depth.
  bool orthographic = false;

  /// View space -> world directions: view space's -z goes to forward(), +x to right(), +y to up().
  glm::dquat orientation() const;
  glm::dvec3 eye() const;
  glm::dvec3 forward() const;  ///< unit, from the eye towards the target
  glm::dvec3 right() const;    ///< unit, the image's +x
  glm::dvec3 up() const;       ///< unit, the image's +y (y grows upwards, unlike pixel rows)

  /// World -> view space (rigid): glm::lookAt from the eye to the target with up().
  glm::dmat4 view_matrix() const;
  /// View space -> clip space, OpenGL convention (NDC z in [-1, 1]); `aspect` = width / height.
  /// glm::perspective (right-handed, NDC z in [-1, 1]); glm::ortho when `orthographic`.
  glm::dmat4 projection_matrix(double aspect) const;

  /// Turns the camera about the target by the given angles (pitch clamped to [-90, 90]).
  void orbit(double dyaw_deg, double dpitch_deg);
  /// Multiplies the distance by `factor` (> 0); near and far planes scale with it.
  void dolly(double factor);
  /// Moves target and eye together by `dx` right and `dy` up, in cm.
  void pan(double dx, double dy);
};

/// The named views. Each frames the box from one direction (eye direction from the box centre):
/// - `back`: from +z, the back of the hand, fingers up, thumb on the left of the image;
/// - `palm`: from -z, the palm, fingers up, thumb on the right;
/// - `side`: from -x, the thumb side, fingers up, the back of the hand on the right;
/// - `front`: from +y, looking down the fingers from their tips towards the wrist, the back of the
///   hand at the top of the image, the thumb on the right;
/// - `three_quarter`: halfway between back and side (yaw -45 degrees), 25 degrees from above
///   (from the fingertips' side), the default view of the editor.
enum class NamedView { front, back, palm, side, three_quarter };

/// All the names as written on the command line: "front", "back", "palm", "side", "three-quarter".
std::vector<std::string> named_view_names();
/// The name of `view` as written on the command line.
std::string to_string(NamedView view);
/// Parses a view name ("three-quarter" or "three_quarter"); nullopt when unknown.
std::optional<NamedView> parse_named_view(std::string_view name);

/// The axis-aligned box of `points` (empty when there are none), e.g. a mesh's positions to frame.
Box3 bounds_of(std::span<const glm::dvec3> points);

/// A camera with `view`'s direction and field of view `fov_y_deg`, aimed at the centre of `box`,
/// at the smallest distance where all eight corners of the box project inside the image of
/// aspect `aspect` (width / height) with `margin` (a fraction of the half-width, e.g. 0.08) to
/// spare; near and far planes enclose the box with room for the ground grid. An empty or
/// degenerate box is framed as a 1 cm cube around its centre (or the origin).
Camera frame_box(const Box3& box, NamedView view, double aspect, double fov_y_deg = 30, double margin = 0.08);

}  // namespace handrig::view
