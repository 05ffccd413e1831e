#pragma once
// A digit's cross-section profile: the skin cut by planes square to the digit, from its tip
// inwards, following the digit's middle as it bends; where the skin stands off the middle on the
// back and on the palm's side at each cut. The knuckles show in it: the skin bulges over a joint's
// back and creases under its palm side (digit_joints.h reads them).
#include <vector>

#include "mesh/mesh.h"

namespace handrig {

/// One cut. Lengths in mesh units; `dorsal`, `palmar`, `left`, `right` are the distances from
/// `origin` along the cut's plane to the first skin hit that way (back, palm, and the two sides
/// across the digit), or -1 when the ray meets no skin within four `DigitProbe::radius` of it.
struct DigitSection {
  double s = 0;          ///< arc length from the tip along the digit's middle
  glm::dvec3 origin;     ///< where the cut's rays start (the middle as tracked so far)
  glm::dvec3 centre;     ///< the digit's middle in this cut: `origin` re-centred between the hits
  glm::dvec3 along;      ///< unit, the cut's normal, pointing towards the tip
  glm::dvec3 back;       ///< unit, in the cut's plane, towards the back of the hand
  double dorsal = -1, palmar = -1, left = -1, right = -1;
  bool in_digit = false;  ///< both sides hit within the digit's width (before the webs)
};

/// What digit_profile needs to know of the digit.
struct DigitProbe {
  glm::dvec3 tip;       ///< the skin's end of the digit
  glm::dvec3 inward;    ///< unit, from the tip towards the digit's base (a first guess)
  glm::dvec3 back;      ///< unit, out of the back of the hand (the palm's plane's normal)
  double radius = 0;    ///< about the digit's half-width, mesh units (> 0)
  double step = 0;      ///< distance between cuts, mesh units (> 0)
  double reach = 0;     ///< how far from the tip to cut, mesh units
  /// The cuts go straight on along `inward` from `tip`, neither re-centred nor turned (a line
  /// through the palm chosen by the caller, rather than the digit's middle).
  bool straight = false;
};

/// The cuts of `mesh` (closed or not; seam copies need not be welded) along the digit from
/// `probe.tip` inwards, every `probe.step` up to `probe.reach`. Each cut's centre is re-centred
/// between the skin it meets across and through the digit while the digit is free of the palm (so
/// the cuts follow a curled digit); from the first cut whose sides are not the digit's (the webs,
/// the palm) the cuts go straight on, along the digit's last bone. Empty when `probe`'s lengths
/// are not positive.
std::vector<DigitSection> digit_profile(const Mesh& mesh, const DigitProbe& probe);

}  // namespace handrig
