#include <cmath>
#include <string>

#include "dffd/finite.h"
#include "mesh/mesh_io_detail.h"

namespace handrig::mesh_io_detail {

void check_finite(const std::string& path, const Mesh& mesh, const std::string& consequence) {
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    if (!is_finite(mesh.positions[i]))
      fail(path, "vertex " + std::to_string(i) + " (counting from 0) has a non-finite coordinate" + consequence);
  for (const auto& uv : mesh.uvs)
    if (!std::isfinite(uv[0]) || !std::isfinite(uv[1])) fail(path, "a texture coordinate is not finite" + consequence);
  for (const auto& n : mesh.normals)
    if (!is_finite(n)) fail(path, "a normal is not finite" + consequence);
}

void check_read_mesh(const std::string& path, const Mesh& mesh, const Origins& origins) {
  if (mesh.positions.empty()) fail(path, "has no vertices");
  if (mesh.triangles.empty()) fail(path, "has no faces");
  check_finite(path, mesh, "");
  check_manifold(path, mesh, origins);
}

void check_writable(const std::string& path, const Mesh& mesh) {
  const std::string nothing = "; nothing was written";
  const auto check_indices = [&](const std::vector<std::array<int, 3>>& triangles, std::size_t count,
                                 const char* what) {
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (int i : triangles[t])
        if (i < 0 || static_cast<std::size_t>(i) >= count)
          fail(path, "triangle " + std::to_string(t) + " refers to " + what + " " + std::to_string(i) + " of " +
                         std::to_string(count) + nothing);
  };
  check_indices(mesh.triangles, mesh.positions.size(), "vertex");
  check_indices(mesh.uv_triangles, mesh.uvs.size(), "texture coordinate");
  check_indices(mesh.normal_triangles, mesh.normals.size(), "normal");
  if (!mesh.uv_triangles.empty() && mesh.uv_triangles.size() != mesh.triangles.size())
    fail(path, "the mesh has texture coordinates for " + std::to_string(mesh.uv_triangles.size()) + " of " +
                   std::to_string(mesh.triangles.size()) + " triangles" + nothing);
  if (!mesh.normal_triangles.empty() && mesh.normal_triangles.size() != mesh.triangles.size())
    fail(path, "the mesh has normals for " + std::to_string(mesh.normal_triangles.size()) + " of " +
                   std::to_string(mesh.triangles.size()) + " triangles" + nothing);
  check_finite(path, mesh, nothing);
}

}  // namespace handrig::mesh_io_detail
