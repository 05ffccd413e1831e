#pragma once
// Pose correctives (issue 18): morph targets that remove what the fitted LBS cannot reproduce.
//
// Each vertex belongs to one joint's region: of the joints it has an LBS weight of at least 2% on
// that are on one chain with its heaviest joint (its ancestors and descendants, not another
// digit's), the deepest, of two as deep the one it has more weight on (the root joint for
// vertices on the forearm alone), i.e. the joint whose crease it is nearest to. The residual over
// the sample poses, taken back to rest space (the inverse of the vertex's blended rotation), is
// compressed per region by PCA; of all regions' principal components the `count` that explain the
// most at one vertex (max over the region's vertices of sigma^2 |v_i|^2: the worst residuals, not
// the most skin) become the morph targets. A target's weight is a ridge regression of its PCA
// coefficient on piecewise-linear (hat) functions of the angles of the region's joint, its parent,
// its children, its siblings and its neighbours (neighbour_joints, with a grid of the two joints'
// first DOFs), each hat shifted to be 0 at angle 0, so the rest pose has all weights 0; the fit
// is stored as one table per driving DOF or grid.
#include <vector>

#include "bake/baked_skin.h"

namespace handrig {

struct CorrectiveFitInput {
  const Skeleton* skeleton = nullptr;
  const BakedWeights* weights = nullptr;
  const std::vector<JointAngles>* poses = nullptr;  ///< S sample poses
  /// S * V * 3 rest-space residuals: residuals[(s * V + v) * 3 + axis], mesh units.
  const std::vector<float>* residuals = nullptr;
  std::size_t vertex_count = 0;
  int count = 32;  ///< morph targets in all
  int knots = 5;   ///< table knots per DOF across its limits (and 0 if inside them)
};

/// A joint's neighbours: the joints at its depth under its grandparent but of another parent (for
/// a hand's MCP, the MCPs of the fingers beside it), the nearest and those within 1.5 times its
/// distance from the joint's centre; none for a joint without a grandparent.
std::vector<int> neighbour_joints(const Skeleton& skeleton, int joint);

/// Region of each vertex (a joint index), as described above.
std::vector<int> corrective_regions(const Skeleton& skeleton, const BakedWeights& weights);

/// Up to `count` correctives (fewer when the residual has fewer non-negligible components).
std::vector<Corrective> fit_correctives(const CorrectiveFitInput& input);

}  // namespace handrig
