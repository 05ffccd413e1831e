#pragma once
// The procedural hand: an adult right hand's skin as a closed triangle mesh, and where the default
// skeleton's joints sit inside it, as plain data (the rig builds its skeleton from it).
//
// Conventions: centimetres; wrist at the origin: the centre of the flat wrist cut, which lies in
// the plane y = 0 with the hand in y >= 0; fingers along +y; palm facing -z, back of the hand +z;
// thumb on the -x side, little finger on +x. Triangles are counter-clockwise seen from outside.
// Hand length 19 cm (wrist cut to the tip of the middle finger), breadth about 8.5 cm across the
// metacarpal heads, middle finger about 8 cm from the webs beside its base to its tip. The rest
// pose is a relaxed flat hand: fingers slightly spread and slightly flexed (2, 6 and 5 degrees at
// mcp, pip and dip), the thumb beside and in front of the palm, its pad facing the index.
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace handrig {

/// One rotational degree of freedom of a joint. A positive angle turns the joint's distal part
/// about `axis` (unit, rest world space) by the right-hand rule; limits in degrees.
struct HandDof {
  std::string name;  ///< "flex", "abduct" or "deviation"
  glm::dvec3 axis;
  double min_deg = 0, max_deg = 0;
};

/// A joint of the default skeleton (DESIGN.md section 3). Its local rotation is
/// R = R(dofs[0].axis, a0) * R(dofs[1].axis, a1): the second DOF is applied first.
struct HandJoint {
  std::string name;
  std::string parent;  ///< "" for the root, `wrist`
  glm::dvec3 center;         ///< rest centre, cm, inside the skin
  std::vector<HandDof> dofs;
};

/// The generated hand.
struct Hand {
  Mesh mesh;                     ///< closed, outward-oriented 2-manifold, no self-intersection
  std::vector<HandJoint> joints;  ///< default_hand_joints(): parents before children
};

struct HandOptions {
  /// 0: the default mesh, 15k-40k vertices (edges of about 1.3 mm). Each step up splits every
  /// triangle in four (about 4x the vertices) and puts the new vertices on the smooth skin:
  /// 1 gives 100k+ vertices, for benchmarks; 3 about 6.8M. Must be 0..3.
  int resolution = 0;
};

/// Generates the hand. Deterministic: the same options give the same mesh bit for bit.
/// Coordinates are rounded to 1e-6 cm. Takes a few seconds at resolution 0 (one core). Throws
/// std::invalid_argument for a resolution outside 0..3.
Hand make_hand(const HandOptions& options = {});

/// The default skeleton alone (fast: no meshing), 20 joints, parents before children:
/// - `wrist` (flex about -x: positive bends the hand towards the palm, -70..80; deviation about
///   -z: positive is ulnar deviation, towards the little finger, -20..30), centre 1 cm inside the
///   wrist cut;
/// - `index_cmc`, `middle_cmc`, `ring_cmc`, `pinky_cmc` (flex: the palm's arch, 0..5, 0..8,
///   0..14, 0..20), children of `wrist`, at the bases of the metacarpals;
/// - `{finger}_mcp` (flex -20..90; abduct -20..20, positive spreads the finger away from the
///   middle finger, for the middle finger itself towards the thumb), child of `{finger}_cmc`,
///   under the knuckle; `{finger}_pip` (flex 0..110) and `{finger}_dip` (flex -10..80) at the
///   finger's creases, each a child of the previous joint;
/// - `thumb_cmc` (flex -20..50; abduct 0..60, positive moves the thumb away from the palm and
///   the index), child of `wrist`; `thumb_mcp` (flex -10..60); `thumb_ip` (flex -15..80).
/// Joint centres of the digits lie on the bone line, about 45% of the digit's thickness from its
/// palm side. Every flex axis runs across its digit, perpendicular to the bone, oriented so that
/// positive flex moves the distal part towards the palm side (the thumb's pad side for the thumb,
/// which faces the palm and the index).
std::vector<HandJoint> default_hand_joints();

}  // namespace handrig
