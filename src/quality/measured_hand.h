#pragma once
// A rest skin and its skeleton prepared once for measuring posed skins (pose_measures.h): bones,
// digits, the webs' crotches, the welded skin, the hand's length and what the rest skin already
// has (self-intersections, vertices inside).
#include <vector>

#include "mesh/mesh.h"
#include "mesh/vertex_weld.h"
#include "quality/skin_contacts.h"
#include "quality/web_crotches.h"
#include "rig/bone_layout.h"
#include "rig/skeleton.h"

namespace handrig::quality {

struct MeasuredHand {
  Mesh rest;  ///< V vertices in the file's order (seam copies included)
  Skeleton skeleton;
  BoneLayout bones;
  std::vector<int> digit;   ///< per vertex: vertex_digits (its digit's first joint; the palm: the root; -1)
  std::vector<int> digits;  ///< the digits: joints at depth 1 with joints below them, and the thumb's metacarpal
  std::vector<Crotch> crotches;  ///< between neighbouring fingers, and the thumb's first web
  VertexWeld weld;
  Mesh welded;                ///< the rest skin with its seam copies welded
  BoneLayout welded_bones;    ///< `bones` with `owner` per welded vertex (its first copy's)
  double hand_length = 0;     ///< the farthest bone tip from the root joint's centre, mesh units
  double mean_edge = 0;       ///< mean edge length of the rest skin, mesh units
  SkinContacts rest_contacts; ///< what the rest skin already has
};

/// Prepares `rest` with `skeleton` (`tips`: a file's tip joints, as bone_layout takes them).
/// Throws InputError when the skeleton does not sit in the skin (bone_layout).
MeasuredHand measured_hand(const Mesh& rest, const Skeleton& skeleton, const std::map<std::string, glm::dvec3>& tips = {});

/// The digit (a MeasuredHand::digits entry) that joint j belongs to, -1 for the palm and the root.
int digit_of_joint(const Skeleton& skeleton, int j);

}  // namespace handrig::quality
