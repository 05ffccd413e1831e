#pragma once
// Checks of a hand skeleton and its skin that catch what would otherwise rig silently wrong: a flex
// axis that bends a digit backwards, a DOF name posing cannot address, a joint outside the skin, a
// missing or extra joint, an open or unwelded mesh.
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "rig/skeleton.h"

namespace handrig {

struct HandFindings {
  std::vector<std::string> errors;  ///< each names the joint (or the mesh) and what is wrong
  std::vector<std::string> notes;   ///< not wrong, worth saying: an open mesh, welded seams, extra joints
};

/// The skeleton against the default hand (DESIGN.md §3): every default joint present (extra ones
/// are a note); DOF names only `flex`, `abduct`, `deviation`; each digit joint's flex axis such that
/// a positive angle moves the bone towards the palm (for the fingers and the wrist: the palm's
/// normal from the knuckles, knuckle_frame; for the thumb: towards the palm or across it to the
/// little finger). `left`: the hand is a left one. Names outside the default hand skip the axis test.
HandFindings check_hand_skeleton(const Skeleton& skeleton, bool left);

/// The skin: seam copies welded (a note with their count), an open skin (a note with its boundary
/// edge count); for a closed skin, each joint centre inside it (an error naming the joint).
HandFindings check_hand_skin(const Mesh& mesh, const Skeleton& skeleton);

/// Both, errors joined into one message (empty when none): "joint index_pip: ...; joint ...".
std::string joined_errors(const HandFindings& findings);

}  // namespace handrig
