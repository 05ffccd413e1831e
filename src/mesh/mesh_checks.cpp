#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "dffd/finite.h"
#include "mesh/mesh_io_detail.h"

namespace handrig::mesh_io_detail {
namespace {

/// Whether every directed edge occurs once and the link of every vertex (the edges (b, c) opposite
/// it in its triangles (v, b, c)) is one path or one cycle. Edge (v, b) occurs once when b starts
/// one link edge of v; then no link vertex ends two either (that is edge (c, v) twice), and a walk
/// along the link from its start (the one vertex that ends no edge, or any on a cycle) meets every
/// link edge exactly when the link is one path or cycle.
bool single_fans(std::size_t vertex_count, const std::vector<std::array<int, 3>>& triangles) {
  std::vector<std::atomic<int>> count(vertex_count + 1);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangles.size(), 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t f = r.begin(); f < r.end(); ++f)
      for (const int v : triangles[f]) count[v + 1].fetch_add(1, std::memory_order_relaxed);
  });
  std::vector<int> first(vertex_count + 1, 0);
  for (std::size_t v = 1; v <= vertex_count; ++v) first[v] = first[v - 1] + count[v].load(std::memory_order_relaxed);
  for (std::size_t v = 0; v < vertex_count; ++v) count[v].store(first[v], std::memory_order_relaxed);
  std::vector<std::pair<int, int>> link(first.back());  // per vertex, its link edges (b, c), in any order
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangles.size(), 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t f = r.begin(); f < r.end(); ++f)
      for (int k = 0; k < 3; ++k)
        link[count[triangles[f][k]].fetch_add(1, std::memory_order_relaxed)] = {triangles[f][(k + 1) % 3], triangles[f][(k + 2) % 3]};
  });
  std::atomic<bool> single = true;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertex_count, 1 << 12), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<std::pair<int, int>> edges;
    std::vector<int> ends;
    for (std::size_t v = r.begin(); v < r.end() && single.load(std::memory_order_relaxed); ++v) {
      if (first[v] == first[v + 1]) continue;
      edges.assign(link.begin() + first[v], link.begin() + first[v + 1]);
      const std::size_t d = edges.size();
      const bool small = d <= 16;
      bool once = true;
      if (small) {
        for (std::size_t i = 0; i < d; ++i)
          for (std::size_t j = i + 1; j < d; ++j) once &= edges[i].first != edges[j].first;
      } else {
        std::sort(edges.begin(), edges.end());  // by start
        for (std::size_t i = 1; i < d; ++i) once &= edges[i].first != edges[i - 1].first;
        ends.clear();
        for (const auto& e : edges) ends.push_back(e.second);
        std::sort(ends.begin(), ends.end());
      }
      if (!once) {
        single = false;
        break;
      }
      const auto ends_an_edge = [&](int u) {
        if (!small) return std::binary_search(ends.begin(), ends.end(), u);
        return std::any_of(edges.begin(), edges.end(), [&](const auto& e) { return e.second == u; });
      };
      const auto starting = [&](int u) -> std::ptrdiff_t {
        if (!small) {
          const auto it = std::lower_bound(edges.begin(), edges.end(), std::pair<int, int>{u, INT32_MIN});
          return it != edges.end() && it->first == u ? it - edges.begin() : -1;
        }
        for (std::size_t i = 0; i < d; ++i)
          if (edges[i].first == u) return static_cast<std::ptrdiff_t>(i);
        return -1;
      };
      // An open fan starts at the one link vertex that ends no edge; a closed one anywhere.
      std::ptrdiff_t start = 0;
      for (std::size_t i = 0; i < d; ++i)
        if (!ends_an_edge(edges[i].first)) {
          start = static_cast<std::ptrdiff_t>(i);
          break;
        }
      std::size_t walked = 1;
      for (int at = edges[start].second; walked < d; ++walked) {
        const std::ptrdiff_t next = starting(at);
        if (next < 0 || next == start) break;
        at = edges[next].second;
      }
      if (walked != edges.size()) single = false;
    }
  });
  return single;
}

/// A sufficient test for OpenMesh's halfedge structure to take every triangle, in parallel: no
/// index out of range, no triangle with a repeated corner, every directed edge once, every vertex
/// in one fan. When it fails, OpenMesh (check_manifold) decides and names the first triangle.
bool plainly_manifold(const Mesh& mesh) {
  const std::size_t n = mesh.positions.size();
  if (n >= static_cast<std::size_t>(INT32_MAX)) return false;
  std::atomic<bool> plain = true;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t f = r.begin(); f < r.end(); ++f) {
      const auto& t = mesh.triangles[f];
      for (const int v : t)
        if (v < 0 || static_cast<std::size_t>(v) >= n) plain = false;
      if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) plain = false;
    }
  });
  return plain && single_fans(n, mesh.triangles);
}

}  // namespace

void check_manifold_fast(const std::string& path, const Mesh& mesh, const Origins& origins) {
  if (!plainly_manifold(mesh)) check_manifold(path, mesh, origins);
}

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
  check_manifold_fast(path, mesh, origins);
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
