#pragma once
// A hand as the auto-rig takes it from a file: the mesh, and the skeleton it is rigged with — a
// skeleton file's, the file's own (file_skeleton.h) or the default one fitted (default_skeleton_fit.h)
// — with the side of the hand and what the checks (hand_checks.h) found. The command line's
// `autorig` and `skeleton` and the editor's File > Import share it.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh_file.h"
#include "rig/skeleton.h"

namespace handrig::exchange {

struct HandImportOptions {
  std::string mesh_name;                 ///< --mesh NAME: the mesh within the file
  std::optional<std::string> skeleton;   ///< --skeleton FILE: a handrig-skeleton file
  bool fit = false;                      ///< --fit: ignore the file's skeleton, fit the default one
  std::optional<std::string> joint_map;  ///< --joint-map FILE
};

struct ImportedHand {
  Mesh mesh;
  MeshFileInfo info;
  Skeleton skeleton;
  bool left = false;
  std::map<std::string, glm::dvec3> tips;  ///< the file's tip joints (`index_tip`, ...), for AutorigOptions::tips
  std::string skeleton_from;       ///< "the skeleton file S", "the file's skeleton (N joints)", "the default skeleton, fitted"
  std::vector<std::string> notes;  ///< one line each: which mesh, units, welded seams, open skin, inferred joints
  /// The file's skin weights by the hand's joint names (file_skin_weights.h), mapped when the file's
  /// skeleton is taken; empty otherwise, or when the file has none.
  std::vector<std::vector<std::pair<std::string, double>>> skin_weights;
};

/// Reads `path` (read_mesh, with the exchange formats registered) and takes its skeleton: the
/// skeleton file if given, else the file's own unless `fit`, else the default one fitted (right or
/// left). Then the checks: the skeleton's (missing joint, DOF names, backwards flex) and the
/// skin's (joints outside it). Throws InputError naming the file and the joint on any error;
/// notes are returned.
ImportedHand import_hand(const std::string& path, const HandImportOptions& options);

/// What a mesh read says about itself, for notes: "mesh 'Hand' (skinned, 24 joints), 5124 vertices,
/// metres, +Y up".
std::string describe_mesh(const MeshFile& file);

}  // namespace handrig::exchange
