#pragma once
// What an engine runs in place of the DFFD (issue 18): linear blend skinning with at most 4 or 8
// joints a vertex, plus pose-corrective morph targets whose weights are piecewise-linear functions
// of joint angles. Lengths in mesh units, angles in degrees.
//
// A corrective's weight for a pose is the sum over its drivers of the driver's table evaluated at
// that driver's angle: linear between knots (`angles`, increasing), constant beyond the ends. Its
// deltas are added to the rest positions of its vertices before skinning (glTF morph targets).
#include <array>
#include <span>
#include <vector>

#include "rig/skeleton.h"

namespace handrig {

/// LBS weights: `influences` slots per vertex. A slot's joint is a Skeleton index or -1 for the
/// forearm (nothing moves it). Weights are >= 0 and sum to 1; unused slots have weight 0.
struct BakedWeights {
  int influences = 4;
  std::vector<int> joints;      ///< V * influences
  std::vector<double> weights;  ///< V * influences
  std::size_t vertex_count() const { return influences ? weights.size() / influences : 0; }
};

/// One DOF's contribution to a corrective's weight: a piecewise-linear table; or, with `dof2`,
/// two DOFs together (of one joint, or of `joint` and `joint2`): a bilinear table over the grid
/// angles x angles2.
struct CorrectiveDriver {
  int joint = 0;
  int dof = 0;
  std::vector<double> angles;  ///< knots, degrees, increasing
  std::vector<double> values;  ///< the table's value at each knot; 2D: [i * angles2.size() + k]
  int dof2 = -1;               ///< the second DOF of a 2D table, or -1
  std::vector<double> angles2;  ///< its knots
  int joint2 = -1;              ///< the joint `dof2` belongs to when not `joint` (-1: `joint`)
  int second_joint() const { return joint2 < 0 ? joint : joint2; }
};

/// One morph target: rest-space deltas of some vertices and the map from a pose to its weight.
struct Corrective {
  int joint = 0;  ///< the joint whose region of skin it corrects (for names and reports)
  std::vector<int> vertices;  ///< sorted
  std::vector<glm::dvec3> deltas;   ///< one per vertex of `vertices`, mesh units
  std::vector<CorrectiveDriver> drivers;
};

struct BakedSkin {
  BakedWeights weights;
  std::vector<Corrective> correctives;
};

/// The table at the pose's angles (the 1D table at `angles[driver.joint][driver.dof]`), linear
/// (bilinear) between knots, constant beyond the ends.
double evaluate_driver(const CorrectiveDriver& driver, const JointAngles& angles);
/// Hat functions of `knots` at `angle` (the piecewise-linear basis: out[k] is 1 at knot k, 0 at
/// the others; constant beyond the ends). `out` has knots.size() entries.
void knot_hats(const std::vector<double>& knots, double angle, std::span<double> out);
/// A corrective's weight for `angles`: the sum of its drivers' tables.
double corrective_weight(const Corrective& corrective, const JointAngles& angles);

/// x' = sum_k w_k T_{j_k}(x + sum_t m_t d_t(x)), T from forward_kinematics of `angles` (identity
/// for the forearm), m_t the correctives' weights (none when `with_correctives` is false). `rest`
/// and `out` have V entries.
void evaluate_baked_skin(const BakedSkin& skin, std::span<const glm::dvec3> rest, const Skeleton& skeleton,
                         const JointAngles& angles, bool with_correctives, std::span<glm::dvec3> out);

}  // namespace handrig
