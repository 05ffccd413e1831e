#pragma once
// Placing the default hand skeleton in a hand mesh that comes without one.
#include <array>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "rig/skeleton.h"

namespace handrig {

/// A hand's principal frame: its centroid, its long axis `y` towards the fingers, `x` across the
/// palm away from the thumb, `z = x × y` out of the back of a right hand; `length` its extent
/// along y, mesh units.
struct HandFrame {
  glm::dvec3 centre, x, y, z;
  double length = 0;
  double wrist_end = 0;  ///< where the skin ends below the wrist, along y from the centre (negative)
};

/// The frame of `mesh`, a right hand in any position: the long axis is its principal axis, the
/// finger end is the end whose cross-section splits into several fingers, the thumb side the side
/// that reaches furthest out over the lower half. Throws InputError naming `name` when it cannot
/// tell.
HandFrame hand_frame(const Mesh& mesh, const std::string& name);

/// hand_frame() of the bundled hand (assets/hand.obj), in whose coordinates the default skeleton
/// is given.
extern const HandFrame kBundledHandFrame;

/// Whether `mesh`, whose frame is `frame` (hand_frame: z out of the back of a right hand), is a left
/// hand: the thumb lies on the palm's side of the hand, so a thumb whose farthest-out skin lies,
/// on average, on +z of the hand's centre belongs to a left hand.
bool is_left_hand(const Mesh& mesh, const HandFrame& frame);

/// The middle of the skin's wrist end: the area centroid of the skin within 5% of the hand's length
/// of its wrist end (HandFrame::wrist_end), moved along the frame's y to the end's level. Unlike the
/// point on the principal axis at that level, it stays on the forearm's axis when a spread thumb
/// tilts the principal axes. A skin open at the wrist counts the cap it lacks: its open rim's edges
/// within that band fanned to the rim's middle (without, a missing cap moved the point across the
/// forearm by 1.8% of the hand's length on the family's open-wrist hand).
glm::dvec3 wrist_end_middle(const Mesh& mesh, const HandFrame& frame);
/// wrist_end_middle() of the bundled hand in kBundledHandFrame (a test keeps it in step).
extern const glm::dvec3 kBundledWristEndMiddle;

/// Where the bundled hand's skin ends beyond each digit's last joint (bone_layout's tips of
/// thumb_ip, index_dip, middle_dip, ring_dip, pinky_dip), in its coordinates, in that order.
extern const std::array<glm::dvec3, 5> kBundledTips;
/// The bundled hand's palm width: palm_width() of assets/hand.obj with its skeleton, kBundledTips
/// and kBundledHandFrame's y.
extern const double kBundledPalmWidth;

/// The width of the palm of `mesh`: the extent of the skin that the middle, ring and little
/// fingers' metacarpals own (the nearest bone of `skeleton`, default names; the last bones end at
/// `tips`, thumb to little finger), across the palm from the index's tip to the little finger's
/// (square to `up`, the hand's long axis), mesh units; 0 when that cannot be told. The index's
/// metacarpal is left out: its skin meets the thumb's web, which a spread thumb stretches across.
double palm_width(const Mesh& mesh, const Skeleton& skeleton, const std::array<glm::dvec3, 5>& tips, const glm::dvec3& up);

/// How fit_default_skeleton places the joints.
struct FitOptions {
  /// Each digit's joints moved to the knuckles read from the skin's cross-section profile
  /// (digit_joints.h); false: the scaled and aimed default skeleton as it is.
  bool knuckles_from_skin = true;
};

/// The default skeleton (the bundled hand's, default_hand_joints()) moved, turned and scaled into
/// `mesh`, a right hand in any position: the bundled hand's frame mapped onto the mesh's
/// (hand_frame) from the middle of the wrist's end (wrist_end_middle), scaled by their lengths;
/// turned about that middle so that the four fingertips point at the fingers' tips found on the
/// skin (skin_extremities: the four ends farthest from the wrist along the skin, ordered across the
/// palm; the fifth is the thumb's), the wrist's end's middle then found again along the turned long
/// axis; scaled again by the palm's width (palm_width, so that long or
/// short fingers do not move the palm); then each digit's chain turned about its base joint (a
/// finger's MCP, the thumb's CMC) and scaled so that its tip lands on that digit's tip on the skin
/// (or, when the skin has fewer than five ends, the skin its bones own that reaches furthest that
/// way): a spread or tucked thumb, spread fingers and longer or shorter ones. Then (unless
/// `options` say not) each digit's joints go to its knuckles on the skin (place_digit_joints):
/// other phalanx proportions, curled digits. `notes` (when given) gets a line per joint that kept
/// the default proportions for want of a clear knuckle. Throws InputError naming `name` when it
/// cannot tell the frame or when a joint would fall outside the skin.
Skeleton fit_default_skeleton(const Mesh& mesh, const std::string& name, const FitOptions& options = {},
                              std::vector<std::string>* notes = nullptr);

/// fit_default_skeleton for a right or left hand (is_left_hand): a left hand is mirrored across its
/// frame's x, fitted, and the skeleton mirrored back, each axis `a` turned into `-M a` so that the
/// mirrored motion keeps its sense (positive flex still curls towards the palm).
struct FittedSkeleton {
  Skeleton skeleton;
  bool left = false;
  std::vector<std::string> notes;  ///< fit_default_skeleton's notes
};
FittedSkeleton fit_hand_skeleton(const Mesh& mesh, const std::string& name, const FitOptions& options = {});

}  // namespace handrig
