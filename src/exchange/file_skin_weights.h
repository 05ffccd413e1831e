#pragma once
// A file's own skin weights (MeshFileInfo::skin_weights, by the file's joints) given by the
// default hand's joint names, mapped as file_skeleton.h maps the joints: a user's map first, then
// joint_names.h. What a user's engine runs today, for `handrig quality`'s "file" baseline.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mesh/mesh_file.h"

namespace handrig::exchange {

/// Per vertex of the mesh (the file's order), its (joint name, weight) pairs: the default hand's
/// name of the file's joint; a tip's weight goes to its digit's last joint (`index_tip` ->
/// `index_dip`, `thumb_tip` -> `thumb_ip`); a joint that is not a hand joint, or of the other
/// hand, is named "" (it does not move with the hand). Empty when the file has no skin weights.
std::vector<std::vector<std::pair<std::string, double>>> file_skin_weights(const MeshFileInfo& info,
                                                                           const std::map<std::string, std::string>& joint_map = {});

}  // namespace handrig::exchange
