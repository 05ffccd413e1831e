#pragma once
// Control points of a DFFD (DESIGN.md §2) and the generated box cage that encloses them.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "dffd/box3.h"

namespace handrig {

enum class PointKind { Standard, Constraint, Inflation };

const char* to_string(PointKind kind);
std::optional<PointKind> point_kind_from_string(const std::string& name);

/// One control point at rest. A constraint point names the mesh vertex it sits on: that vertex
/// follows it exactly.
struct ControlPoint {
  glm::dvec3 rest;
  PointKind kind = PointKind::Standard;
  double weight = 1.0;
  std::optional<int> vertex;  ///< bound mesh vertex (constraint points only)
};

/// The box cage: the 8 corners of the axis-aligned box of the mesh and the control points, scaled
/// about its centre. Cage corners never move; they make every mesh vertex interior.
struct CageSpec {
  bool enabled = true;
  double scale = 1.5;
};

/// The 8 cage corners for the box of `vertices` and `controls` (empty if the cage is off).
std::vector<glm::dvec3> cage_corners(const CageSpec& cage, std::span<const glm::dvec3> vertices,
                               std::span<const ControlPoint> controls);

/// Bounding box of mesh vertices and control points, the box the cage is made from.
Box3 rig_box(std::span<const glm::dvec3> vertices, std::span<const ControlPoint> controls);
/// The same from the mesh's box, for repeated calls.
Box3 rig_box(Box3 mesh_box, std::span<const ControlPoint> controls);
/// Cage corners for a given rig box.
std::vector<glm::dvec3> cage_corners(const CageSpec& cage, const Box3& box);

/// Throws InputError for a control set DFFD cannot work with: fewer than 4 points, non-finite
/// positions or weights, weights <= 0, a constraint vertex out of range. `what` names the source
/// (e.g. a file) in the messages.
void check_control_set(std::span<const ControlPoint> controls, std::size_t vertex_count,
                       const std::string& what);

}  // namespace handrig
