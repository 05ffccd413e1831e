#pragma once
// Crosstalk: how far a bend of one digit moves the skin of the others, beyond their webs and in
// the webs themselves.
#include <span>
#include <vector>

#include "mesh/mesh.h"
#include "quality/web_crotches.h"
#include "rig/bone_layout.h"
#include "rig/skeleton.h"

namespace handrig::quality {

/// The largest displacement from rest of one of `vertices`, and the vertex (-1: none).
struct Displacement {
  double distance = 0;  ///< mesh units
  int vertex = -1;
};
Displacement largest_displacement(std::span<const glm::dvec3> rest, std::span<const glm::dvec3> posed, const std::vector<int>& vertices);

/// The skin of the digits `digits` but `except`, split at the webs: the vertices of their phalanges
/// beyond the crotches of their webs (by more than `margin`, mesh units: about an edge, the
/// precision of a crotch), and the web skin below (proximal-bone vertices up to there).
struct DigitSkin {
  std::vector<int> beyond_webs, webs;
};
DigitSkin digit_skin(const Mesh& rest, const BoneLayout& bones, const Skeleton& skeleton, const std::vector<int>& digit,
                     const std::vector<Crotch>& crotches, const std::vector<int>& digits, int except, double margin);

}  // namespace handrig::quality
