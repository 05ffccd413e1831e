#pragma once
// The webs between digits and where a bend creases the skin: the crotch of each web (the highest
// point of the seam where two fingers' skins meet) and the crease centres of a bend.
#include <vector>

#include "mesh/mesh.h"
#include "rig/bone_layout.h"
#include "rig/skeleton.h"

namespace handrig::quality {

/// Fraction along joint j's bone of the point `p` (0 at the joint, 1 at the bone's end; the
/// largest over j's segments; -inf when j has none).
double along_bone(const BoneLayout& bones, int j, const glm::dvec3& p);

/// The crotch of the web between two neighbouring digits: the highest point (along the proximal
/// bone) of the skin where one finger's skin runs on into the other's. The finger's first line, the
/// digital crease at its base, runs through it (Moccozet & Magnenat-Thalmann, Fig. 3, line 9).
struct Crotch {
  int digit_a = -1, digit_b = -1;  ///< the two digits (vertex_digits numbers)
  int vertex = -1;
  double level_a = 0, level_b = 0;  ///< how far along each digit's proximal bone the web reaches, fractions
};

/// The webs' crotches between the digits `digits` (vertex_digits numbers, `digit` per vertex) of
/// `rest`. A digit's proximal bone is that of its joint at depth 2 in the skeleton.
std::vector<Crotch> web_crotches(const Mesh& rest, const BoneLayout& bones, const Skeleton& skeleton,
                                 const std::vector<int>& digit, const std::vector<int>& digits);

/// Where a bend creases the skin: a ball about a centre.
struct Crease {
  glm::dvec3 centre;
  double radius = 0;  ///< mesh units
};

/// Where a bend of `joints` creases the skin: about each joint's centre, within `radius` plus the
/// skin's thickness there (the mean distance of the joint's bone's vertices from it), and, for a
/// digit's proximal joint (depth 2), about the crotches of the webs beside that digit, within
/// `radius`.
std::vector<Crease> creases(const Mesh& rest, const Skeleton& skeleton, const BoneLayout& bones, const std::vector<Crotch>& crotches,
                            const std::vector<int>& joints, double radius);

}  // namespace handrig::quality
