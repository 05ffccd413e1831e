#pragma once
// What the quality tool measures on a posed skin (README.md here): broken vertices, faces turned
// over, volume of a segment pair, self-intersections, crosstalk between fingers.
#include <span>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "rig/bone_layout.h"
#include "rig/skeleton.h"

namespace handrig::quality {

/// Faces whose posed normal points against their rest normal turned by the rotation of the joint
/// that moves their bone (the face's first vertex's owner).
struct Flips {
  int count = 0;
  int away_from_creases = 0;  ///< of them, farther than `crease_radius` from every crease centre
};

int non_finite_vertices(std::span<const glm::dvec3> posed);

Flips turned_over_faces(const Mesh& rest, std::span<const glm::dvec3> posed, const BoneLayout& bones,
                        const std::vector<Rigid>& world, const std::vector<glm::dvec3>& crease_centres, double crease_radius);

/// The crotch of the web between two neighbouring fingers: the highest point (along the proximal
/// bone) of the skin where one finger's skin runs on into the other's. The finger's first line, the
/// digital crease at its base, runs through it (Moccozet & Magnenat-Thalmann, Fig. 3, line 9).
struct Crotch {
  int digit_a = -1, digit_b = -1;  ///< the two fingers (vertex_digits numbers)
  int vertex = -1;
  double level_a = 0, level_b = 0;  ///< how far along each finger's proximal bone the web reaches, fractions
};
/// The webs' crotches between the fingers `fingers` (digits, vertex_digits numbers) of `rest`.
std::vector<Crotch> web_crotches(const Mesh& rest, const BoneLayout& bones, const Skeleton& skeleton,
                                 const std::vector<int>& digit, const std::vector<int>& fingers);

/// Where a bend of `joints` creases the skin: the joints' centres and, for a finger's proximal
/// joint, the crotches of the webs beside that finger.
std::vector<glm::dvec3> crease_centres(const Mesh& rest, const Skeleton& skeleton, const std::vector<Crotch>& crotches,
                                 const std::vector<int>& joints);

/// Volume enclosed by the faces all of whose vertices belong to `joints`, with each of the
/// region's boundary loops closed by a fan from its centroid, cm^3.
double region_volume(const Mesh& mesh, std::span<const glm::dvec3> positions, const BoneLayout& bones,
                     const std::vector<int>& joints);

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

/// Fraction along joint j's bone of the point `p` (0 at the joint, 1 at the bone's end).
double along_bone(const BoneLayout& bones, int j, const glm::dvec3& p);

}  // namespace handrig::quality
