#pragma once
// A file's skeleton (MeshFileInfo::joints, read by gltf_import / assimp_import) made into the default hand's
// skeleton (DESIGN.md §3): its joints found by name (joint_names.h, or a user's map), the default
// tree and DOF limits, centres from the file, and every DOF axis derived from the geometry — not
// from the file's local frames: each default axis is carried from the bundled hand's frame at that
// joint (along the bone, towards the palm, across) into the file's, so that positive flex curls
// the digit towards the palm (right-hand rule) and abduct runs across it. Left hands get the
// mirrored skeleton: flex still curls towards the palm.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "exchange/joint_names.h"
#include "mesh/mesh_file.h"
#include "rig/knuckle_frame.h"
#include "rig/skeleton.h"

namespace handrig::exchange {

struct FileSkeleton {
  Skeleton skeleton;              ///< the default hand's joints and tree
  Side side = Side::Right;        ///< right or left hand
  std::string side_from;          ///< "names" or "geometry"
  std::map<std::string, glm::dvec3> tips;  ///< `{digit}_tip` -> the file's tip joint, where it has one
  std::vector<std::string> notes;  ///< what was inferred or left out, one line each, naming the joint
};

/// The hand skeleton of the file's joints in `info` (`file` names it in messages), nullopt when
/// the file has no joints. `joint_map` (file name -> default name) is tried before the built-in
/// schemes. A finger's missing metacarpal (`*_cmc`, as Mixamo has none) is placed between the wrist
/// and its MCP as in the bundled hand, with a note. When both hands' joints are present, the side
/// with more joints is taken. Throws InputError naming the file and the joint when a joint the rig
/// needs is missing (the message lists the file's names that were not understood), or two file
/// joints map to one name.
std::optional<FileSkeleton> file_hand_skeleton(const MeshFileInfo& info, const std::string& file,
                                               const std::map<std::string, std::string>& joint_map = {});

/// The default skeleton's DOF axes re-derived for joint centres `centres` (default names; tips
/// optional): every default joint must be in `centres`. `left`: a mirrored hand.
Skeleton hand_skeleton_at(const std::map<std::string, glm::dvec3>& centres, const std::map<std::string, glm::dvec3>& tips, bool left);

}  // namespace handrig::exchange
