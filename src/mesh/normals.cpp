#include "mesh/normals.h"

namespace handrig {

std::vector<glm::dvec3> vertex_normals(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles) {
  std::vector<glm::dvec3> normals(positions.size());
  for (const auto& t : triangles) {
    // The cross product's length is twice the area: it weights by area as it is.
    const glm::dvec3 n = glm::cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]);
    for (const int v : t) normals[v] += n;
  }
  for (glm::dvec3& n : normals)
    if (const double length = glm::length(n); length > 0) n = n * (1.0 / length);
  return normals;
}

void refresh_normals(Mesh& mesh) {
  if (mesh.normals.empty()) return;
  mesh.normals = vertex_normals(mesh.positions, mesh.triangles);
  mesh.normal_triangles = mesh.triangles;
}

}  // namespace handrig
