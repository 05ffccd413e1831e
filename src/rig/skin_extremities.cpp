#include "rig/skin_extremities.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>

namespace handrig {
namespace {

using Adjacency = std::vector<std::vector<std::pair<int, double>>>;

Adjacency edge_graph(const Mesh& mesh) {
  Adjacency graph(mesh.vertex_count());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const double d = glm::distance(mesh.positions[a], mesh.positions[b]);
      graph[a].emplace_back(b, d);  // each edge twice per side, once per triangle: harmless
      graph[b].emplace_back(a, d);
    }
  return graph;
}

/// Dijkstra from `sources` over `graph`, stopping past `limit`; distances (INFINITY unreached).
std::vector<double> distances(const Adjacency& graph, const std::vector<int>& sources, double limit) {
  std::vector<double> d(graph.size(), INFINITY);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (const int s : sources) d[s] = 0, queue.emplace(0.0, s);
  while (!queue.empty()) {
    const auto [dist, v] = queue.top();
    queue.pop();
    if (dist > d[v] || dist > limit) continue;
    for (const auto& [u, w] : graph[v])
      if (dist + w < d[u]) d[u] = dist + w, queue.emplace(d[u], u);
  }
  return d;
}

/// Whether no vertex within `radius` of `v` along the skin lies farther from the wrist: a Dijkstra
/// from `v` that stops at the first such vertex or past `radius`. `d` holds INFINITY for every
/// vertex on entry and on return (only the vertices it reached are reset).
bool is_peak(const Adjacency& graph, const std::vector<double>& from_wrist, int v, double radius, std::vector<double>& d) {
  std::vector<int> touched{v};
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  d[v] = 0;
  queue.emplace(0.0, v);
  bool peak = true;
  while (!queue.empty() && peak) {
    const auto [dist, x] = queue.top();
    queue.pop();
    if (dist > d[x]) continue;
    if (from_wrist[x] > from_wrist[v]) peak = false;
    for (const auto& [u, w] : graph[x])
      if (dist + w <= radius && dist + w < d[u]) {
        if (!std::isfinite(d[u])) touched.push_back(u);
        d[u] = dist + w, queue.emplace(d[u], u);
      }
  }
  for (const int u : touched) d[u] = INFINITY;
  return peak;
}

}  // namespace

std::vector<int> skin_extremities(const Mesh& mesh, const std::vector<int>& sources, double radius, std::size_t count) {
  if (sources.empty() || count == 0) return {};
  const Adjacency graph = edge_graph(mesh);
  const std::vector<double> from_wrist = distances(graph, sources, INFINITY);
  // The candidates, farthest first: the vertices no neighbour of which is farther.
  std::vector<int> candidates;
  for (std::size_t v = 0; v < graph.size(); ++v) {
    if (!std::isfinite(from_wrist[v]) || graph[v].empty()) continue;
    bool peak = true;
    for (const auto& [u, w] : graph[v]) peak = peak && from_wrist[u] <= from_wrist[v];
    if (peak) candidates.push_back(static_cast<int>(v));
  }
  std::sort(candidates.begin(), candidates.end(),
            [&](int a, int b) { return from_wrist[a] != from_wrist[b] ? from_wrist[a] > from_wrist[b] : a < b; });
  std::vector<double> scratch(graph.size(), INFINITY);
  std::vector<int> out;
  for (const int v : candidates) {
    if (out.size() == count) break;
    if (is_peak(graph, from_wrist, v, radius, scratch)) out.push_back(v);
  }
  return out;
}

}  // namespace handrig
