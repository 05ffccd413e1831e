#pragma once
// The bake as JSON text: the correctives' joint-angle-to-weight map for a glTF node's `extras`,
// and the error report `handrig export --json` writes.
//
// extras: {"handrig_correctives": {"version": 1,
//   "joints": {"index_pip": [{"dof": "flex", "axis": [x, y, z]}], ...},   rest-space DOF axes
//   "nodes": {"index_pip": "index_pip", ...},   each joint's node name (the source file's, if any)
//   "targets": [{"name": "index_pip_0", "region": "index_pip",
//                "drivers": [{"joint": "index_pip", "dof": "flex",
//                             "angles": [0, 27.5, ...], "values": [0, 0.31, ...]},
//                            {"joint": "index_mcp", "dof": "flex", "angles": [...],
//                             "dof2": "abduct", "angles2": [...], "values": [...]},
//                            {"joint": "index_mcp", "dof": "flex", "angles": [...],
//                             "joint2": "middle_mcp", "dof2": "flex", "angles2": [...],
//                             "values": [...]}, ...]}, ...]}}
// Morph weight t for a pose = the sum over target t's drivers of its table at the DOF's angle
// (degrees; linear between knots, constant beyond the ends); a driver with `dof2` is a bilinear
// table over two DOFs, of one joint or (with `joint2`) of `joint` and `joint2`, values row-major
// (values[i * len(angles2) + k] at angles[i], angles2[k]). A joint's angles are those of
// handrig's skeleton: its local rotation is R(axis0, a0) R(axis1, a1) about its centre.
#include <string>

#include "bake/bake.h"

namespace handrig {

/// Morph target names, in order: REGION_JOINT_k.
std::vector<std::string> corrective_names(const BakedSkin& skin, const Skeleton& skeleton);

std::string corrective_extras_json(const BakedSkin& skin, const Skeleton& skeleton);

/// {"format": "handrig-export-report", "version": "1.0", "units": UNITS, "influences": n,
///  "correctives": N, "sample_poses": S, "held_out_poses": H, "hand_size": d,
///  "error": {"fitted_lbs": {"mean": m, "worst": w}, "with_correctives": ..., "distance_lbs": ...}}
/// with lengths in `units` (the rig's) and also in millimetres (`error_mm`) when `mm_per_unit` > 0.
std::string bake_report_json(const BakeReport& report, int influences, int correctives, const std::string& units,
                             double mm_per_unit);

}  // namespace handrig
