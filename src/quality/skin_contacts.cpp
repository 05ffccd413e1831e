#include "quality/skin_contacts.h"

#include <algorithm>

#include "mesh/mesh_queries.h"
#include "mesh/normals.h"

namespace handrig::quality {

SkinContacts skin_contacts(const Mesh& welded, std::span<const glm::dvec3> positions) {
  Mesh posed = welded;
  posed.positions.assign(positions.begin(), positions.end());
  SkinContacts out;
  out.intersecting_pairs = static_cast<long>(self_intersecting_pairs(posed));
  // A vertex lies on the skin itself: what is tested is a point just outside its own surface (along
  // its normal, by a thousandth of the mean edge), which is inside only where another part of the
  // skin encloses it.
  const std::vector<glm::dvec3> normals = vertex_normals(posed.positions, posed.triangles);
  double edges = 0;
  for (const auto& t : posed.triangles)
    for (int k = 0; k < 3; ++k) edges += glm::distance(posed.positions[t[k]], posed.positions[t[(k + 1) % 3]]);
  const double step = 1e-3 * edges / (3.0 * static_cast<double>(std::max<std::size_t>(1, posed.triangles.size())));
  const MeshInsideTest inside(posed);
  for (std::size_t v = 0; v < posed.positions.size(); ++v) out.inside_vertices += inside.contains(posed.positions[v] + normals[v] * step);
  return out;
}

}  // namespace handrig::quality
