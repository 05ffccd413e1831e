#include "render/skin_uvs.h"

namespace handrig::render {

std::vector<std::array<float, 2>> vertex_uvs(const Mesh& mesh) {
  if (mesh.uvs.empty() || mesh.uv_triangles.size() != mesh.triangles.size()) return {};
  std::vector<std::array<float, 2>> out(mesh.positions.size(), {0.0f, 0.0f});
  std::vector<bool> set(mesh.positions.size(), false);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[f][k], t = mesh.uv_triangles[f][k];
      if (t < 0 || static_cast<std::size_t>(t) >= mesh.uvs.size()) return {};
      if (v < 0 || static_cast<std::size_t>(v) >= out.size() || set[v]) continue;
      out[v] = {static_cast<float>(mesh.uvs[t][0]), static_cast<float>(mesh.uvs[t][1])};
      set[v] = true;
    }
  return out;
}

}  // namespace handrig::render
