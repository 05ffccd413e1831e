#pragma once
// Where crosstalk comes from: the vertex that moved most and the moved control points among its
// natural neighbours, the ones that carry another digit's motion to it (handrig quality --where).
#include <string>
#include <vector>

#include "rig/bone_layout.h"
#include "rig/rig_deformer.h"

namespace handrig::quality {

/// One line per moved neighbour of vertex `v` (largest coordinate first, at most `lines`), after a
/// line naming the vertex, its bone and its place along it.
std::vector<std::string> crosstalk_report(const RigDeformer& deformer, const BoneLayout& bones, const JointAngles& angles,
                                          int v, const std::vector<glm::dvec3>& rest, int lines = 4);

/// How many of `vertices` have a moved control point among their natural neighbours.
int vertices_reached(const RigDeformer& deformer, const JointAngles& angles, const std::vector<int>& vertices);

}  // namespace handrig::quality
