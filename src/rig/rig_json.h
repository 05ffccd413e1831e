#pragma once
// Parts shared by handrig's JSON files (rig, skeleton, pose, DFFD job): reading them with checks
// that name the JSON pointer, and writing them. Private to src/rig (uses nlohmann_json).
#include <functional>
#include <span>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "dffd/deformer.h"
#include "mesh/mesh.h"
#include "rig/json_reader.h"
#include "rig/rig.h"

namespace handrig {

/// "%.9g"-style numbers and "(x, y, z)" points for messages.
std::string format_number(double x, int digits = 9);
std::string format_vec3(const glm::dvec3& p);

/// The mesh path in `field`, resolved against the folder of `file_path` unless absolute; it must
/// name an existing file, not a folder.
std::string resolve_mesh_path(const JsonValue& field, const std::string& file_path);

/// `degree` (1 or 3, default 3) and `cage` ({"kind": "box", "scale": s > 1} or {"kind": "none"})
/// from the object `settings`.
DffdOptions read_dffd_settings(const JsonValue& settings);
nlohmann::ordered_json dffd_settings_json(const DffdOptions& options);

/// `joints` (DESIGN.md §4): unique names, parents by name (or null) with no cycles, one or two
/// DOFs with unique names, non-zero axes (normalised on reading), min <= max; an optional
/// `source_name` (the joint's name in the mesh file it came from), non-empty and unique.
Skeleton read_joints(const JsonValue& joints);
nlohmann::ordered_json joints_json(const Skeleton& skeleton);

/// `{joint: {dof: degrees}}`, every joint and DOF known to `skeleton`.
PoseAngles read_pose_angles(const JsonValue& pose, const Skeleton& skeleton);
nlohmann::ordered_json pose_json(const PoseAngles& pose);

/// At least 4 points, no two at one place (both named), not all in one plane. `pointer_of(k)` is
/// the pointer of point k's position.
void check_control_geometry(const JsonValue& list, const std::vector<glm::dvec3>& positions,
                            const std::function<std::string(std::size_t)>& pointer_of);

/// Checks the constraint points of `controls` against `mesh` (read from `mesh_path`): vertex in
/// range, at most one point per vertex, each point on its vertex within 1e-6 of the mesh's box
/// diagonal. Errors name `file` and `pointer_of(k)` + `vertex_field` or + `position_field`.
void check_constraints_on_mesh(const std::string& file, const std::string& mesh_path, const Mesh& mesh,
                               std::span<const ControlPoint> controls,
                               const std::function<std::string(std::size_t)>& pointer_of,
                               const std::string& vertex_field, const std::string& position_field);

}  // namespace handrig
