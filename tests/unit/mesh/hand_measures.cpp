#include "hand_measures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

namespace handrig::testing {

std::vector<std::vector<glm::dvec3>> cross_section_loops(const Mesh& mesh, int axis, double value) {
  // Each cut triangle gives a segment between two cut edges; segments sharing an edge are on
  // the same loop (union-find over the cut edges).
  std::map<std::pair<int, int>, int> edge_id;
  std::vector<glm::dvec3> crossing;
  std::vector<int> parent;
  const auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& t : mesh.triangles) {
    int ids[2], n = 0;
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const double da = mesh.positions[a][axis] - value, db = mesh.positions[b][axis] - value;
      if ((da < 0) == (db < 0)) continue;
      const auto key = std::minmax(a, b);
      auto [it, inserted] = edge_id.try_emplace(key, static_cast<int>(crossing.size()));
      if (inserted) {
        const double s = da / (da - db);
        crossing.push_back(mesh.positions[a] + (mesh.positions[b] - mesh.positions[a]) * s);
        parent.push_back(it->second);
      }
      if (n < 2) ids[n++] = it->second;
    }
    if (n == 2) parent[find(ids[0])] = find(ids[1]);
  }
  std::map<int, std::vector<glm::dvec3>> loops;
  for (std::size_t i = 0; i < crossing.size(); ++i) loops[find(static_cast<int>(i))].push_back(crossing[i]);
  std::vector<std::vector<glm::dvec3>> out;
  for (auto& [root, points] : loops) out.push_back(std::move(points));
  return out;
}

std::optional<double> ray_hit(const Mesh& mesh, const glm::dvec3& origin, const glm::dvec3& direction) {
  std::optional<double> best;
  for (const auto& t : mesh.triangles) {
    // Moller-Trumbore.
    const glm::dvec3 a = mesh.positions[t[0]], e1 = mesh.positions[t[1]] - a, e2 = mesh.positions[t[2]] - a;
    const glm::dvec3 p = glm::cross(direction, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-14) continue;
    const glm::dvec3 s = origin - a;
    const double u = glm::dot(s, p) / det;
    if (u < 0 || u > 1) continue;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(direction, q) / det;
    if (v < 0 || u + v > 1) continue;
    const double d = glm::dot(e2, q) / det;
    if (d > 0 && (!best || d < *best)) best = d;
  }
  return best;
}

double smallest_angle_deg(const Mesh& mesh, std::size_t t) {
  double smallest = 180;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3& o = mesh.positions[mesh.triangles[t][k]];
    const glm::dvec3 u = mesh.positions[mesh.triangles[t][(k + 1) % 3]] - o;
    const glm::dvec3 v = mesh.positions[mesh.triangles[t][(k + 2) % 3]] - o;
    const double c = std::clamp(glm::dot(u, v) / (glm::length(u) * glm::length(v)), -1.0, 1.0);
    smallest = std::min(smallest, std::acos(c) * 180 / 3.14159265358979323846);
  }
  return smallest;
}

std::string closed_manifold_problem(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return "a triangle repeats a vertex";
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1)
      return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " is used " +
             std::to_string(count) + " times in one direction";
    if (!directed.count({edge.second, edge.first}))
      return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " has no opposite";
  }
  // Around each vertex, the edges (a -> b) opposite it in its triangles must chain into one cycle.
  std::vector<std::map<int, int>> next(mesh.vertex_count());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) next[t[k]][t[(k + 1) % 3]] = t[(k + 2) % 3];
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    if (next[v].empty()) return "vertex " + std::to_string(v) + " is in no triangle";
    const int start = next[v].begin()->first;
    int at = start;
    std::size_t steps = 0;
    do {
      const auto it = next[v].find(at);
      if (it == next[v].end()) return "the link of vertex " + std::to_string(v) + " is open";
      at = it->second;
      ++steps;
    } while (at != start && steps <= next[v].size());
    if (steps != next[v].size()) return "the link of vertex " + std::to_string(v) + " is not a single disk";
  }
  return "";
}

int euler_characteristic(const Mesh& mesh) {
  std::set<std::pair<int, int>> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  return static_cast<int>(mesh.vertex_count()) - static_cast<int>(edges.size()) + static_cast<int>(mesh.face_count());
}

glm::dvec3 rotate_about(const glm::dvec3& p, const glm::dvec3& center, const glm::dvec3& axis, double degrees) {
  const double a = degrees * 3.14159265358979323846 / 180;
  const glm::dvec3 r = p - center;
  // Rodrigues' formula.
  return center + r * std::cos(a) + glm::cross(axis, r) * std::sin(a) + axis * (glm::dot(axis, r) * (1 - std::cos(a)));
}

}  // namespace handrig::testing
