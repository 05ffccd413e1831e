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
/// and the middle one (PIP, the thumb's MCP) go where the cuts' profile creases (the skin nearest
/// the digit's middle on the palm's side, less the bulge on the back) within 40% of a bone's
/// length of where the default proportions put them, measured from the joint found before; a
/// joint whose window shows no crease deeper than a twentieth of the digit's width keeps the
/// default proportions' place along the digit (on the cuts' middle line), and gets a line in
/// `notes`. The bases (finger MCPs, the thumb's CMC) stay where the palm's fit put them. Axes:
/// a finger's flex axes are square to its bones and to `back` (the palm's normal, out of the back
/// of a right hand): bone x palm side; the thumb's DOF axes turn with its bones. `length` is the
/// hand's length, mesh units.
void place_digit_joints(const Mesh& mesh, std::vector<HandJoint>& joints, const std::array<glm::dvec3, 5>& tips, const glm::dvec3& back,
                        double length, std::vector<std::string>& notes);

/// Per finger (index to little), the point nearest to its MCP in `joints` on the middle line of
/// its cross-sections, followed from its tip (`tips[1..4]`) along the finger and on straight into
/// the palm (where an MCP sits on its proximal phalanx's line); none when the skin has no cuts
/// there. The other arguments as place_digit_joints'.
std::array<std::optional<glm::dvec3>, 4> mcps_on_finger_lines(const Mesh& mesh, const std::vector<HandJoint>& joints,
                                                             const std::array<glm::dvec3, 5>& tips, const glm::dvec3& back, double length);

}  // namespace handrig
