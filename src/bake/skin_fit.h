#pragma once
// Linear-blend-skinning weights fitted to a rig's DFFD over sample poses (issue 18). Each vertex's
// candidate joints come from its natural neighbours: the joints that move the control points its
// frozen DFFD row names (a wrinkle-line point turns by half its joint's angle, so both the joint
// and its parent are candidates; cage corners and points in no wrinkle stand for the forearm, -1).
// Per vertex the fit minimises sum over poses |sum_k w_k T_k(x) - x_dffd|^2 with w >= 0,
// sum w = 1, at most `influences` non-zero, plus a tiny pull towards the natural-neighbour weights
// summed per joint (which only decides what the poses leave undetermined).
#include <span>
#include <vector>

#include "bake/baked_skin.h"
#include "rig/rig_deformer.h"

namespace handrig {

/// A vertex's candidate joints (-1: the forearm) and its prior weight on each (summing to 1).
struct VertexCandidates {
  std::vector<int> joints;
  std::vector<double> prior;
};

/// One entry per vertex of the rig's mesh.
std::vector<VertexCandidates> candidate_joints(const RigDeformer& rig);

/// Accumulates the normal equations pose by pose, then solves each vertex.
class SkinFit {
 public:
  /// `rest` and `candidates` have V entries; `size` is the hand's size (mesh units), which sets
  /// the scale of the regularisation.
  SkinFit(std::span<const glm::dvec3> rest, std::vector<VertexCandidates> candidates, double size);

  /// One pose: the joints' world transforms (forward_kinematics) and the DFFD skin (V entries).
  void add_pose(const std::vector<Rigid>& world, std::span<const glm::dvec3> target);
  /// The weights, at most `influences` per vertex (>= 1).
  BakedWeights solve(int influences) const;

 private:
  std::vector<glm::dvec3> rest_;
  std::vector<VertexCandidates> candidates_;
  std::vector<std::size_t> offsets_;  // per vertex: start of its m x m block in gram_
  std::vector<double> gram_;
  double size_;
  int poses_ = 0;
};

}  // namespace handrig
