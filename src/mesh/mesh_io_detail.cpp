#include <algorithm>

#include "mesh/mesh_io_detail.h"

namespace handrig::mesh_io_detail {

std::optional<int> repeated_corner(const std::vector<int>& corners) {
  if (corners.size() <= 8) {
    for (std::size_t i = 0; i < corners.size(); ++i)
      for (std::size_t j = i + 1; j < corners.size(); ++j)
        if (corners[i] == corners[j]) return corners[i];
    return std::nullopt;
  }
  std::vector<int> sorted = corners;
  std::sort(sorted.begin(), sorted.end());
  const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  if (twice != sorted.end()) return *twice;
  return std::nullopt;
}

void fan_triangulate(const std::vector<int>& corners, std::vector<std::array<int, 3>>& out) {
  for (std::size_t k = 1; k + 1 < corners.size(); ++k) out.push_back({corners[0], corners[k], corners[k + 1]});
}

void add_polygon(const std::vector<int>& corners, int line, Mesh& mesh, Origins& origins) {
  const int face = static_cast<int>(origins.line_of_face.size());
  origins.line_of_face.push_back(line);
  fan_triangulate(corners, mesh.triangles);
  origins.face_of_triangle.resize(mesh.triangles.size(), face);
}

}  // namespace handrig::mesh_io_detail
