#include "dffd/control_set.h"

#include "dffd/box3.h"
#include "dffd/error.h"
#include "dffd/finite.h"

namespace handrig {

const char* to_string(PointKind kind) {
  switch (kind) {
    case PointKind::Standard: return "standard";
    case PointKind::Constraint: return "constraint";
    case PointKind::Inflation: return "inflation";
  }
  return "standard";
}

std::optional<PointKind> point_kind_from_string(const std::string& name) {
  if (name == "standard") return PointKind::Standard;
  if (name == "constraint") return PointKind::Constraint;
  if (name == "inflation") return PointKind::Inflation;
  return std::nullopt;
}

Box3 rig_box(std::span<const glm::dvec3> vertices, std::span<const ControlPoint> controls) {
  Box3 box;
  for (const glm::dvec3& v : vertices) box.extend(v);
  for (const ControlPoint& c : controls) box.extend(c.rest);
  return box;
}

Box3 rig_box(Box3 mesh_box, std::span<const ControlPoint> controls) {
  for (const ControlPoint& c : controls) mesh_box.extend(c.rest);
  return mesh_box;
}

std::vector<glm::dvec3> cage_corners(const CageSpec& cage, std::span<const glm::dvec3> vertices,
                               std::span<const ControlPoint> controls) {
  return cage_corners(cage, rig_box(vertices, controls));
}

std::vector<glm::dvec3> cage_corners(const CageSpec& cage, const Box3& box) {
  if (!cage.enabled) return {};
  const glm::dvec3 c = box.center();
  glm::dvec3 half = (box.hi - box.lo) * (0.5 * cage.scale);
  // A flat box (all points in a plane) still needs a 3D cage.
  const double pad = 0.5 * cage.scale * box.diagonal();
  for (int i = 0; i < 3; ++i)
    if (half[i] < 1e-3 * pad) half[i] = std::fmax(1e-3 * pad, 1e-9);
  std::vector<glm::dvec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back({c.x + ((i & 1) ? half.x : -half.x), c.y + ((i & 2) ? half.y : -half.y),
                       c.z + ((i & 4) ? half.z : -half.z)});
  return corners;
}

void check_control_set(std::span<const ControlPoint> controls, std::size_t vertex_count,
                       const std::string& what) {
  for (std::size_t i = 0; i < controls.size(); ++i) {
    const ControlPoint& c = controls[i];
    const std::string where = what + ": control point " + std::to_string(i);
    if (!is_finite(c.rest)) throw InputError(where + ": position is not finite");
    if (!std::isfinite(c.weight) || c.weight <= 0)
      throw InputError(where + ": weight must be a finite number > 0");
    if (c.vertex && (*c.vertex < 0 || static_cast<std::size_t>(*c.vertex) >= vertex_count))
      throw InputError(where + ": vertex " + std::to_string(*c.vertex) + " is out of range (mesh has " +
                       std::to_string(vertex_count) + " vertices)");
    if (c.vertex && c.kind != PointKind::Constraint)
      throw InputError(where + ": only constraint points are bound to a vertex");
  }
}

}  // namespace handrig
