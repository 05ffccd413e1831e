#pragma once
// A rig frozen once, posed many times: pose -> control points (posing.h) -> DFFD of the skin,
// evaluated per rigid group of points (point_groups.h, grouped_deformer.h): the same skin as
// Deformer::deform of control_pose() to float rounding, at about the cost of skinning.
#include <optional>
#include <span>
#include <vector>

#include "dffd/deformer.h"
#include "dffd/grouped_deformer.h"
#include "mesh/vertex_weld.h"
#include "rig/point_groups.h"
#include "rig/posing.h"
#include "rig/rig.h"

namespace handrig {

/// How RigDeformer::pose evaluates the skin. Grouped costs about 95 bytes a vertex and a pass
/// over the rows at the freeze, and then poses at the cost of skinning: for many poses. Rows, for
/// a pose or two, evaluates Deformer::deform (about 8x the cost of skinning a pose, nothing more
/// kept).
enum class PoseEvaluation { Grouped, Rows };

class RigDeformer {
 public:
  /// Freezes the rig's control points over `rest_vertices` (V vertices) with the rig's DFFD
  /// settings on `threads` threads (0: all cores). Throws InputError for a control set DFFD cannot
  /// use.
  RigDeformer(Rig rig, std::span<const glm::dvec3> rest_vertices, int threads = 0,
              PoseEvaluation evaluation = PoseEvaluation::Grouped);

  const Rig& rig() const { return rig_; }
  const PointMotions& motions() const { return motions_; }
  const Deformer& deformer() const { return deformer_; }
  const PointGroups& groups() const { return groups_; }
  /// The grouped evaluator; only with PoseEvaluation::Grouped.
  const GroupedDeformer& grouped() const { return *grouped_; }

  /// Deformed positions, Jacobians and weights of the control points for `angles`.
  ControlPose control_pose(const JointAngles& angles) const;
  /// The posed skin: `out` has V entries. Copies of one rest position (a seam split by a file's
  /// uvs or normals, vertex_weld.h) come out equal to the bit.
  void pose(const JointAngles& angles, std::span<glm::dvec3> out) const;
  std::vector<glm::dvec3> pose(const JointAngles& angles) const;

 private:
  Rig rig_;
  PointMotions motions_;
  Deformer deformer_;
  PointGroups groups_;
  std::optional<GroupedDeformer> grouped_;
  VertexWeld weld_;
};

}  // namespace handrig
