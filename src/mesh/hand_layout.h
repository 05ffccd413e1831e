#pragma once
// The anatomy of the procedural right hand as numbers: where its bones and joints are and how
// thick its digits are. Both the skin (hand_shape.h) and the default skeleton (hand_generator.h)
// are built from it, so they always agree.
//
// Conventions, as everywhere in the hand: centimetres; wrist at the origin (centre of the flat
// wrist cut in the plane y = 0, the hand in y > 0); fingers along +y; palm facing -z, back +z;
// thumb on the -x side, little finger on +x.
#include <array>
#include <string>

#include <glm/glm.hpp>

namespace handrig::hand_detail {

/// One digit as a chain of three skinned bone segments between four points.
struct Digit {
  std::string name;  ///< "thumb", "index", "middle", "ring" or "pinky"
  /// Carpometacarpal joint: the base of the metacarpal. For the thumb it is also chain[0].
  glm::dvec3 cmc;
  /// Joint centres from proximal to distal, then the centre of the fingertip's end sphere:
  /// fingers mcp, pip, dip, tip; the thumb cmc, mcp, ip, tip.
  std::array<glm::dvec3, 4> chain;
  /// Half-width of the digit's skin at each chain point, cm.
  std::array<double, 4> radius;
  /// Per segment k (chain[k] -> chain[k+1]): unit direction along the bone.
  std::array<glm::dvec3, 3> along;
  /// Per segment: unit direction perpendicular to `along` towards the pad (palmar) side.
  std::array<glm::dvec3, 3> palmar;
  /// Thickness (palmar to dorsal) over width of the cross-section.
  double depth = 0.9;

  /// Flex axis of the joint at chain[k] (unit, across the digit): positive rotation about it
  /// (right-hand rule) turns segment k towards its palmar side.
  glm::dvec3 flex_axis(int k) const { return glm::cross(along[k], palmar[k]); }
  /// The skin's extreme point at the tip, cm.
  glm::dvec3 tip() const { return chain[3] + along[2] * radius[3]; }
};

struct HandLayout {
  glm::dvec3 wrist;                  ///< centre of the wrist joint
  std::array<Digit, 5> digits;  ///< thumb, index, middle, ring, pinky
  const Digit& thumb() const { return digits[0]; }
};

/// The adult right hand everything is built from: hand length 19 cm (wrist crease to the tip of
/// the middle finger), breadth about 8.5 cm across the metacarpal heads, middle finger about
/// 8 cm from the web at its base to its tip.
HandLayout default_hand_layout();

}  // namespace handrig::hand_detail
