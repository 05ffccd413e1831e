#pragma once
// The DFFD job file (DESIGN.md §4, `"format": "handrig-dffd-job"`, version 1.x): deform any mesh
// with free control points. Example:
//
//   {"format": "handrig-dffd-job", "version": "1.0",
//    "mesh": "finger.obj",                 relative to the job file's folder, or absolute
//    "degree": 3,                          1 or 3 (default 3)
//    "cage": {"kind": "box", "scale": 1.5},  or {"kind": "none"} (default: box, 1.5)
//    "control_points": [
//      {"rest": [0, 0, 0], "deformed": [0, 0.1, 0],
//       "weight": 1,                       optional, > 0 (default 1)
//       "jacobian": [1,0,0, 0,1,0, 0,0,1],  optional, row-major (default: least-squares estimate)
//       "kind": "standard",                optional: "standard" or "inflation"
//       "constraint_vertex": 12},          optional: a constraint point bound to mesh vertex 12
//      ...]}
//
// Every bad input throws InputError naming the job file and the JSON pointer.
#include <string>
#include <vector>

#include "dffd/control_set.h"
#include "dffd/deformer.h"
#include "mesh/mesh.h"

namespace handrig {

/// A DFFD job as read from its file.
struct DffdJob {
  std::string path;                    ///< the job file as given: names it in messages
  std::string mesh_path;               ///< the mesh, resolved against the job file's folder
  DffdOptions options;                 ///< degree and cage
  std::vector<ControlPoint> controls;  ///< rest positions, kinds, weights, constraint vertices
  ControlPose pose;                    ///< deformed positions and Jacobians (nullopt: estimated), one per control
};

/// Reads and checks a job file: syntax, header, types, ranges, the mesh file exists, at least 4
/// control points, none at the same place (both named), not all in one plane. Throws InputError.
DffdJob read_dffd_job(const std::string& path);

/// Checks the job against its mesh: constraint vertices in range, each constraint point on its
/// vertex (within 1e-6 of the mesh's bounding-box diagonal). Throws InputError.
void check_dffd_job_mesh(const DffdJob& job, const Mesh& mesh);

/// Deforms `rest` by the job (after check_dffd_job_mesh): the result keeps the vertex order,
/// faces and texture coordinates; the input's normals no longer fit the surface and are dropped.
/// InputErrors of the DFFD core (a degenerate control set) come out prefixed with the job file.
Mesh apply_dffd_job(const DffdJob& job, const Mesh& rest);

/// Reads the job's mesh and deforms it: read_mesh, check_dffd_job_mesh, apply_dffd_job.
Mesh run_dffd_job(const DffdJob& job);

}  // namespace handrig
