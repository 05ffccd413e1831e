#include "exchange/hand_import.h"

#include "dffd/error.h"
#include "exchange/file_skeleton.h"
#include "exchange/file_skin_weights.h"
#include "exchange/mesh_formats.h"
#include "mesh/mesh_io.h"
#include "rig/default_skeleton_fit.h"
#include "rig/hand_checks.h"
#include "rig/knuckle_frame.h"
#include "rig/skeleton_file.h"

namespace handrig::exchange {

std::string describe_mesh(const MeshFile& file) {
  const Mesh& mesh = file.mesh;
  const MeshFileInfo& info = file.info;
  std::string s = info.name.empty() ? "mesh" : "mesh '" + info.name + "'";
  if (!info.joints.empty()) s += " (skinned, " + std::to_string(info.joints.size()) + " joints)";
  s += ", " + std::to_string(mesh.vertex_count()) + " vertices, " + std::to_string(mesh.face_count()) + " triangles";
  if (!info.units.empty()) s += ", units " + info.units;
  if (!info.up_axis.empty()) s += ", " + info.up_axis + " up";
  if (info.base_colour.width > 0)
    s += ", base-colour texture " + std::to_string(info.base_colour.width) + "x" + std::to_string(info.base_colour.height);
  return s;
}

ImportedHand import_hand(const std::string& path, const HandImportOptions& options) {
  register_exchange_formats();
  ImportedHand hand;
  MeshFile file = read_mesh_file(path, {options.mesh_name});
  hand.notes.push_back(describe_mesh(file));
  hand.mesh = std::move(file.mesh);
  hand.info = std::move(file.info);
  std::optional<FileSkeleton> from_file;
  if (!options.skeleton && !options.fit) {
    const std::map<std::string, std::string> map = options.joint_map ? read_joint_map(*options.joint_map) : std::map<std::string, std::string>{};
    from_file = file_hand_skeleton(hand.info, path, map);
    hand.skin_weights = file_skin_weights(hand.info, map);
  }
  if (options.skeleton) {
    hand.skeleton = read_skeleton(*options.skeleton);
    std::map<std::string, glm::dvec3> centres;
    for (const Joint& j : hand.skeleton.joints()) centres[j.name] = j.center;
    try {
      hand.left = left_from_geometry(centres);
    } catch (const std::out_of_range&) {
      hand.left = false;  // the missing joint is reported by the checks below
    }
    hand.skeleton_from = "the skeleton file " + *options.skeleton;
  } else if (from_file) {
    hand.skeleton = from_file->skeleton;
    hand.left = from_file->side == Side::Left;
    hand.tips = from_file->tips;
    hand.skeleton_from = "the file's skeleton (" + std::to_string(hand.info.joints.size()) + " joints, " +
                         (hand.left ? "left" : "right") + " hand from its " + from_file->side_from + ")";
    hand.notes.insert(hand.notes.end(), from_file->notes.begin(), from_file->notes.end());
  } else {
    const FittedSkeleton fitted = fit_hand_skeleton(hand.mesh, path);
    hand.skeleton = fitted.skeleton;
    hand.left = fitted.left;
    hand.skeleton_from = std::string("the default skeleton, fitted (") + (hand.left ? "left" : "right") + " hand)";
    for (const std::string& note : fitted.notes) hand.notes.push_back("default fit: " + note);
  }
  const HandFindings skeleton = check_hand_skeleton(hand.skeleton, hand.left);
  if (!skeleton.errors.empty()) throw InputError(path + ": " + hand.skeleton_from + ": " + joined_errors(skeleton));
  const HandFindings skin = check_hand_skin(hand.mesh, hand.skeleton);
  if (!skin.errors.empty()) throw InputError(path + ": " + hand.skeleton_from + ": " + joined_errors(skin));
  hand.notes.insert(hand.notes.end(), skeleton.notes.begin(), skeleton.notes.end());
  hand.notes.insert(hand.notes.end(), skin.notes.begin(), skin.notes.end());
  return hand;
}

}  // namespace handrig::exchange
