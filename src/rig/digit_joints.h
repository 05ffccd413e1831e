#pragma once
// A digit's joints put at its knuckles, read from the skin's cross-section profile (digit_profile.h),
// for the default fit (default_skeleton_fit.h).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mesh/hand_generator.h"
#include "mesh/mesh.h"

namespace handrig {

/// Moves the joints of each digit in `joints` (the default skeleton with its default names, already
/// scaled and aimed into `mesh`, which is welded) to the knuckles of the skin. Per digit, from its
/// tip on the skin (`tips`, thumb to little finger) inwards: the last joint (DIP, the thumb's IP)
/// and the middle one (PIP, the thumb's MCP) go to the knuckles of the cuts' profile: where the
/// skin's thickness through the digit (back to palm side) bulges over a joint (the knuckle on its
/// back; the pads between the joints are broader), within 40% of a bone's length of where the
/// default proportions put it, measured from the joint found before, in cuts through the digit
/// alone (before its webs). The thumb's MCP, which sits at its first web, where those cuts end,
/// goes, when they show no knuckle, to the bulge of the thumb's free side (the side across it that
/// the web does not reach) in the cuts past the web, within the same window. A cut whose back or
/// palm ray meets skin farther off than the digit's thickness (a thumb lying against the palm)
/// shows no knuckle. A last joint without one keeps the default's place taken onto the cuts'
/// middle line; a middle joint without one goes onto the middle line where the default's place
/// lies within the digit's half-width of it, else where the middle line comes within the
/// default's bone length of the base. A finger's MCP moves along its proximal bone to the knuckle
/// on the back of the hand (the distal end of the back's crest over the metacarpal's head in the
/// cuts past the webs, which go on straight along the proximal phalanx's line; the crest's peak
/// within 40% of the bone's length of the default's place from the PIP found), keeping its place across the finger and taking the
/// line's depth; where the finger's line shows none, the same crest on the straight line from the
/// PIP found to the palm's fit of the MCP (a note says so); a finger without either moves its MCP
/// along its bone as far as its nearest neighbour's moved (a note says so). A finger's PIP and DIP
/// lie in their cuts kJointDepth (0.064) of the finger's thickness palmward of the middle line,
/// where the default skeleton has them in the bundled hand. Each joint left without a knuckle gets a line in `notes`. The thumb's CMC
/// stays where the palm's fit put it. Axes: a finger's flex axes are the normal of its plane of
/// flexion (its proximal bone x the palm side, `back` being the palm's normal out of the back of a
/// right hand) made square to each bone; the thumb's MCP and IP axes turn with its distal bone.
/// `length` is the hand's length, mesh units.
void place_digit_joints(const Mesh& mesh, std::vector<HandJoint>& joints, const std::array<glm::dvec3, 5>& tips, const glm::dvec3& back,
                        double length, std::vector<std::string>& notes);

/// Per finger (index to little), the point nearest to its MCP in `joints` on the middle line of
/// its cross-sections, followed from its tip (`tips[1..4]`) along the finger and on straight into
/// the palm (where an MCP sits on its proximal phalanx's line); none when the skin has no cuts
/// there. The other arguments as place_digit_joints'.
std::array<std::optional<glm::dvec3>, 4> mcps_on_finger_lines(const Mesh& mesh, const std::vector<HandJoint>& joints,
                                                             const std::array<glm::dvec3, 5>& tips, const glm::dvec3& back, double length);

}  // namespace handrig
