#include <cerrno>
#include <cstring>
#include <fstream>

#include "mesh/mesh_io_detail.h"

namespace handrig::mesh_io_detail {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) fail(path, std::string("cannot be opened: ") + std::strerror(errno));
  const std::streamoff size = in.tellg();
  if (size < 0) fail(path, "cannot be read: not a regular file");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) fail(path, "cannot be read");
  return bytes;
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
