#pragma once
// The rig file (DESIGN.md §4, `"format": "handrig-rig"`, version 1.x). Example:
//
//   {"format": "handrig-rig", "version": "1.0",
//    "mesh": {"path": "finger.obj"},                   relative to the rig file's folder
//    "dffd": {"degree": 3, "cage": {"kind": "box", "scale": 1.5}},
//    "control_points": [
//      {"id": 0, "kind": "constraint", "position": [1, 4, 0], "weight": 1, "vertex": 17},
//      {"id": 5, "kind": "standard", "position": [0, 6, 1.2], "weight": 1, "triangle": 40, "offset": 0.2},
//      {"id": 9, "kind": "inflation", "position": [0, 5, -1.5], "weight": 1}, ...],
//    "skeleton": {"joints": [
//      {"name": "mcp", "parent": null, "center": [0, 0, 0],
//       "dofs": [{"name": "flex", "axis": [-1, 0, 0], "min": -20, "max": 90}]}, ...]},
//    "wrinkles": [
//      {"name": "pip", "joint": "pip", "wrinkle_points": [0, 1, 2], "closed": true,
//       "axis_points": [0, 2], "influenced_points": [5], "inflation_point": 9,
//       "inflation_curve": [[0, 1], [90, 3]]}, ...],
//    "pose": {"pip": {"flex": 45}}}                    optional
//
// Every failure throws InputError naming the file, the JSON pointer and the problem, e.g.
// `hand.rig.json: /wrinkles/3/axis_points/1: control point 77 does not exist`.
#include <memory>
#include <string>
#include <vector>

#include "mesh/atomic_file.h"
#include "mesh/mesh.h"
#include "mesh/mesh_file.h"
#include "rig/rig.h"

namespace handrig {

/// Reads and checks a rig file on its own (everything but the mesh): syntax, header, types,
/// missing fields, non-finite numbers, duplicate ids and names, dangling references, cycles in the
/// joint tree, zero-length axes, axis points outside their wrinkle, a wrinkle with neither or both
/// of `axis_points` and `axis_from`, a cycle of `axis_from`, a degree other than 1 or 3, an
/// inflation curve that is not increasing or not positive, a control set DFFD cannot use.
Rig read_rig(const std::string& path);
/// The same from text; `name` is the file name messages use and the folder `mesh.path` is
/// resolved against.
Rig parse_rig(const std::string& text, const std::string& name);

/// Checks the rig against its mesh: vertex and triangle indices in range, each constraint point
/// on its vertex, no vertex bound twice. `file` names the rig in messages.
void check_rig_mesh(const Rig& rig, const Mesh& mesh, const std::string& file);

/// A rig with its mesh, as the command line and the editor load it.
struct LoadedRig {
  std::string path;       ///< the rig file as given
  std::string mesh_file;  ///< the mesh, resolved against the rig file's folder
  Rig rig;
  Mesh mesh;
  /// The mesh file's base-colour texture, read with the mesh; null when the file has none.
  std::shared_ptr<const MeshFileInfo::Image> base_colour;
};

/// read_rig, then the mesh (missing, unreadable or non-manifold: named as `/mesh/path`), then
/// check_rig_mesh. Nothing is returned unless everything passed.
LoadedRig load_rig(const std::string& path);

/// The rig as file text. Deterministic: the same rig always gives the same bytes, and
/// parse_rig(rig_text(r)) == r.
std::string rig_text(const Rig& rig);

/// Writes the rig atomically to `path`, keeping the previous file as `PATH.bak` (save_with_backup).
void save_rig(const std::string& path, const Rig& rig, SaveIo& io = SaveIo::system());

}  // namespace handrig
