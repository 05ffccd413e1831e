#pragma once
// Small checks of a rig's poses for the auto-rig's targets (issue 16 part 3), computed here from
// the rig API alone: crosstalk beyond the webs, rigidity of carried segments, faces turned over
// against the rest normal turned by its bone, non-finite vertices. Lengths in mesh units.
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "rig/bone_layout.h"
#include "rig/rig_deformer.h"

namespace handrig::testing {

struct PoseMeasures {
  std::string pose;
  double crosstalk = 0;  ///< largest move of a vertex of another digit beyond the webs
  double rigidity = 0;   ///< worst vertex of a carried segment, away from its joints, off its rigid motion
  int flipped = 0;       ///< faces turned over against the rest normal turned by its bone
  int flipped_away = 0;  ///< of those, faces away from the bent joints' creases
  std::vector<int> away_faces;  ///< their triangle indices
  int faces = 0;
  int non_finite = 0;
};

/// A named pose: angles of the first DOF of some joints (degrees).
struct NamedPose {
  std::string name;
  std::vector<std::pair<std::string, double>> flex;
};

/// MCP, PIP and DIP 90 of each finger, MCP and IP 90 of the thumb, and the fist.
std::vector<NamedPose> target_poses();

/// Poses `deformer` (rest skin `mesh`, bones `bones` of the rig's skeleton) and measures.
PoseMeasures measure_pose(const RigDeformer& deformer, const Mesh& mesh, const BoneLayout& bones, const NamedPose& pose);

/// The worst of each measure over `target_poses()` (`pose` names the fist for the faces).
struct WorstMeasures {
  PoseMeasures crosstalk, rigidity, fist;
  int non_finite = 0;
};
WorstMeasures measure_targets(const RigDeformer& deformer, const Mesh& mesh, const BoneLayout& bones);

}  // namespace handrig::testing
