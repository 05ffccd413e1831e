#include "editor/spawn_placement.h"

#include <cmath>
#include <limits>

#include "dffd/box3.h"
#include "dffd/error.h"
#include "dffd/number_limits.h"

namespace handrig::editor {
namespace {

Box3 mesh_box(const Mesh& mesh) {
  Box3 box;
  for (const glm::dvec3& p : mesh.positions) box.extend(p);
  return box;
}

const std::array<int, 3>& triangle_of(const Mesh& rest, int t) {
  if (t < 0 || static_cast<std::size_t>(t) >= rest.face_count())
    throw InputError("triangle " + std::to_string(t) + " does not exist: the mesh has " + std::to_string(rest.face_count()) +
                     " triangles");
  return rest.triangles[t];
}

}  // namespace

glm::dvec3 rest_point(const Mesh& rest, const SkinPick& pick) {
  const auto& tri = triangle_of(rest, pick.triangle);
  glm::dvec3 p;
  for (int k = 0; k < 3; ++k) p += rest.positions[tri[k]] * pick.barycentric[k];
  return p;
}

RigPoint spawned_point(const Mesh& rest, const SkinPick& pick, PointKind kind, int id, std::optional<double> offset,
                       const SpawnOffsets& defaults) {
  const auto& tri = triangle_of(rest, pick.triangle);
  RigPoint point;
  point.id = id;
  point.kind = kind;
  point.triangle = pick.triangle;
  if (kind == PointKind::Constraint) {
    const glm::dvec3 at = rest_point(rest, pick);
    int best = tri[0];
    for (int k = 1; k < 3; ++k)
      if (glm::distance(rest.positions[tri[k]], at) < glm::distance(rest.positions[best], at)) best = tri[k];
    point.vertex = best;
    point.position = rest.positions[best];
    return point;
  }
  const glm::dvec3 a = rest.positions[tri[0]], b = rest.positions[tri[1]], c = rest.positions[tri[2]];
  const glm::dvec3 n = glm::cross(b - a, c - a);
  if (!(glm::length(n) > 0)) throw InputError("triangle " + std::to_string(pick.triangle) + " has no area: it has no normal to spawn along");
  const double fraction = kind == PointKind::Inflation ? defaults.inflation : defaults.standard;
  const double out = offset ? *offset : fraction * mesh_box(rest).diagonal();
  require_magnitude(out, "the offset");
  point.offset = out;
  point.position = (a + b + c) * (1.0 / 3.0) + glm::normalize(n) * out;
  return point;
}

std::optional<int> nearest_free_vertex(const Mesh& rest, const glm::dvec3& p, const std::vector<bool>& taken) {
  std::optional<int> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t v = 0; v < rest.vertex_count(); ++v) {
    if (taken[v]) continue;
    const double d = glm::distance(rest.positions[v], p);
    if (d < best_distance) best = static_cast<int>(v), best_distance = d;
  }
  return best;
}

}  // namespace handrig::editor
