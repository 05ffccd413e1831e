#pragma once
// Everything `handrig quality` measures on one posed skin: broken vertices, faces turned over (at
// a crease or away from one), volume of the bent segments and of the whole skin, self-intersecting
// pairs and vertices inside the skin, crosstalk to the other digits beyond their webs and in them,
// rigidity of the segments the pose carries, seams opened. Lengths in mesh units.
#include <span>
#include <vector>

#include "quality/measured_hand.h"
#include "quality/rigidity.h"
#include "quality/seams.h"
#include "rig/rigid.h"

namespace handrig::quality {

struct PoseMeasures {
  int non_finite = 0;
  int turned_over = 0, turned_over_away = 0;  ///< faces; of them away from every crease
  double bent_volume = 0;   ///< the skin's volume change over the bent segments' rest volume (bent_volume.h)
  double skin_volume = 0;   ///< the whole skin's, likewise
  long intersecting_pairs = 0, inside_vertices = 0;  ///< beyond the rest skin's; -1 when not measured (broken vertices)
  bool crosstalk_measured = false;  ///< the pose bends one digit and there are others
  double crosstalk_beyond_webs = 0, crosstalk_webs = 0;
  int crosstalk_vertex = -1;  ///< the vertex that moved most beyond the webs
  RigidityError rigidity;  ///< vertex -1: no carried segment
  OpenedSeams seams;
  std::vector<int> turned_faces;  ///< for pictures
};

/// The bent segments of a pose: the bent joints' bones and their parents'.
std::vector<int> bent_segments(const Skeleton& skeleton, const JointAngles& angles);

/// Measures `posed` (V positions of hand.rest's vertices) for `angles` (world: their forward
/// kinematics). A face counts as at a crease within 0.1 hand lengths of a web's crotch beside a bent
/// proximal joint, or of a bent joint's centre plus the skin's thickness there (creases()).
PoseMeasures measure_pose(const MeasuredHand& hand, const JointAngles& angles, const std::vector<Rigid>& world,
                          std::span<const glm::dvec3> posed);

/// Per vertex, a value in [0, 1] for a heat map: 1 on the vertices of faces turned over, else the
/// distance off the rigid motion of its bone (bones.owner) where the skin should ride rigidly (its
/// bone unbent, outside every crease of the pose: creases()), over `full` (mesh units), kept in
/// [1e-4, 1]; 0 (drawn as the plain skin) where the skin is meant to bend.
std::vector<float> error_heat(const MeasuredHand& hand, const JointAngles& angles, const std::vector<Rigid>& world,
                              std::span<const glm::dvec3> posed, const PoseMeasures& measures, double full);

}  // namespace handrig::quality
