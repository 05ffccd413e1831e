#pragma once
// The generated hand at a chosen resolution (make_hand: 0 about 26k vertices, 1 about 106k, 2 about
// 424k, 3 about 1.7M), rigged with the bundled rig's control points (assets/hand.rig.json, made by
// `handrig autorig` on the resolution-0 hand: the same hand, so the same points fit every
// resolution; each constraint point re-bound to the vertex nearest to it), posed into a loose fist,
// and the same pose as linear blend skinning with 4 influences over the skeleton's bones.
#include <string>
#include <vector>

#include "bench/lbs.h"
#include "mesh/mesh.h"
#include "rig/posing.h"
#include "rig/rig.h"

namespace handrig::bench {

struct HandScene {
  int resolution = 0;
  Mesh mesh;
  Rig rig;                      ///< the bundled rig, constraint points re-bound to this mesh
  JointAngles angles;           ///< the loose fist
  ControlPose pose;             ///< control points posed (each Jacobian its rotation)
  ControlPose rest_pose;        ///< every angle 0 (inflation points at their curves' rest weights)
  ControlPose one_joint;        ///< only index_pip flexed by 60 degrees: a joint drag's frame
  std::vector<Bone> bones;      ///< the skeleton's bone segments (bone_layout)
  std::vector<Mat34> bone_pose;  ///< the posed world transform of each bone's joint
  ControlPoint probe;           ///< a standard point just outside the index finger: refreeze_local's
  double size = 0;              ///< the mesh's box diagonal, mesh units
};

/// Built on first use for each resolution and kept (a resolution-3 hand takes minutes to mesh).
const HandScene& hand_scene(int resolution);

/// The same for a rig file and its mesh (its constraint points already bound), resolution -1;
/// built on first use for each path and kept.
const HandScene& rig_file_scene(const std::string& path);

/// The vertex count make_hand gives at `resolution`, as the scene was built (builds it).
std::size_t hand_vertices(int resolution);

}  // namespace handrig::bench
