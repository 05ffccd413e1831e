#pragma once
// Pose correctives (issue 18): morph targets that remove what the fitted LBS cannot reproduce.
//
// Each vertex belongs to one joint's region: the deepest joint it has an LBS weight of at least 2%
// on, of two as deep the one it has more weight on (the root joint for vertices on the forearm
// alone), i.e. the joint whose crease it is nearest to. The residual over the sample poses, taken back to rest space (the inverse of the vertex's
// blended rotation), is compressed per region by PCA; of all regions' principal components the
// `count` with the most residual energy become the morph targets. A target's weight is a ridge
// regression of its PCA coefficient on piecewise-linear (hat) functions of the angles of the
// region's joint, its parent, its children and its siblings, each hat shifted to be 0 at angle 0,
// so the rest pose has all weights 0; the fit is stored as one table per driving DOF.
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

/// Region of each vertex (a joint index), as described above.
std::vector<int> corrective_regions(const Skeleton& skeleton, const BakedWeights& weights);

/// Up to `count` correctives (fewer when the residual has fewer non-negligible components).
std::vector<Corrective> fit_correctives(const CorrectiveFitInput& input);

}  // namespace handrig
