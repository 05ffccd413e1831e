#include "mesh/mesh_subdivision.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace handrig {

Mesh subdivide_midpoint(const Mesh& mesh) {
  const int vertex_count = static_cast<int>(mesh.vertex_count());
  Mesh out;
  out.positions = mesh.positions;
  out.positions.reserve(mesh.vertex_count() + 3 * mesh.face_count() / 2 + 3);
  out.triangles.reserve(4 * mesh.face_count());
  std::unordered_map<std::uint64_t, int> midpoints;
  midpoints.reserve(3 * mesh.face_count() / 2 + 3);
  const auto midpoint = [&](int a, int b) {
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
    const auto [it, inserted] = midpoints.try_emplace(key, static_cast<int>(out.positions.size()));
    if (inserted) out.positions.push_back((mesh.positions[a] + mesh.positions[b]) * 0.5);
    return it->second;
  };
  for (const auto& t : mesh.triangles) {
    for (int v : t)
      if (v < 0 || v >= vertex_count) throw std::invalid_argument("subdivide_midpoint: a triangle refers to a missing vertex");
    const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({ab, t[1], bc});
    out.triangles.push_back({ca, bc, t[2]});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

}  // namespace handrig
