#include "rig/natural_neighbor_sets.h"

#include <algorithm>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "dffd/delaunay.h"

namespace handrig {
namespace {

double orient(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  return glm::dot(b - a, glm::cross(c - a, d - a));
}

bool in_sphere(const CellSphere& s, const glm::dvec3& x) {
  const glm::dvec3 d = x - s.center;
  return glm::dot(d, d) < s.squared_radius;
}

/// A cell holding x, walking from `start` across the facets x lies beyond; -1 outside the hull.
int locate(const TetMesh& t, const glm::dvec3& x, int start) {
  int c = start;
  const int limit = 4 * static_cast<int>(t.cell_count()) + 16;
  for (int step = 0; step < limit; ++step) {
    const auto& v = t.cells[c];
    const glm::dvec3 p[4] = {t.points[v[0]], t.points[v[1]], t.points[v[2]], t.points[v[3]]};
    const double whole = orient(p[0], p[1], p[2], p[3]);
    int next = -2;
    for (int k = 0; k < 4 && next == -2; ++k) {
      const int i = (k + step) & 3;  // a turning first facet, so that the walk cannot cycle
      glm::dvec3 q[4] = {p[0], p[1], p[2], p[3]};
      q[i] = x;
      if (orient(q[0], q[1], q[2], q[3]) * whole < 0) next = t.neighbors[c][i];
    }
    if (next == -2) return c;
    if (next < 0) return -1;
    c = next;
  }
  // Rounding kept the walk from settling: any cell whose circumsphere holds x starts the search.
  for (int k = 0; k < static_cast<int>(t.cell_count()); ++k)
    if (in_sphere(t.spheres[k], x)) return k;
  return -1;
}

}  // namespace

NaturalNeighborSets::NaturalNeighborSets(std::span<const glm::dvec3> nodes) {
  std::vector<std::string> labels;
  labels.reserve(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) labels.push_back("node " + std::to_string(i));
  dt_ = std::make_unique<Delaunay>(nodes, labels);
}

NaturalNeighborSets::~NaturalNeighborSets() = default;
const TetMesh& NaturalNeighborSets::tets() const { return dt_->tets(); }
NaturalNeighborSets::NaturalNeighborSets(NaturalNeighborSets&&) noexcept = default;
NaturalNeighborSets& NaturalNeighborSets::operator=(NaturalNeighborSets&&) noexcept = default;

void NaturalNeighborSets::for_each(std::span<const glm::dvec3> vertices, std::span<const char> which,
                                   const std::function<void(int, std::span<const int>)>& visit) const {
  const TetMesh& t = dt_->tets();
  if (t.cell_count() == 0) return;
  const int n = static_cast<int>(vertices.size());
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 2048), [&](const tbb::blocked_range<int>& r) {
    int hint = 0;
    // Per chunk, the query that last saw each cell and each node (so no set is searched).
    std::vector<int> cell_seen(t.cell_count(), -1), node_seen(t.points.size(), -1);
    std::vector<int> stack, nodes;
    for (int v = r.begin(); v < r.end(); ++v) {
      if (!which.empty() && !which[v]) continue;
      const glm::dvec3 x = vertices[v];
      nodes.clear();
      const int c0 = locate(t, x, hint);
      if (c0 >= 0) {
        hint = c0;
        stack.assign(1, c0);
        cell_seen[c0] = v;
        while (!stack.empty()) {
          const int c = stack.back();
          stack.pop_back();
          for (const int k : t.cells[c])
            if (node_seen[k] != v) node_seen[k] = v, nodes.push_back(k);
          for (const int m : t.neighbors[c])
            if (m >= 0 && cell_seen[m] != v) {
              cell_seen[m] = v;
              if (in_sphere(t.spheres[m], x)) stack.push_back(m);
            }
        }
        std::sort(nodes.begin(), nodes.end());
      }
      visit(v, nodes);
    }
  });
}

void NaturalNeighborSets::for_each_coordinates(std::span<const glm::dvec3> vertices, std::span<const char> which,
                                               const std::function<void(int, std::span<const NeighborWeight>)>& visit) const {
  const TetMesh& t = dt_->tets();
  if (t.cell_count() == 0) return;
  const int n = static_cast<int>(vertices.size());
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 512), [&](const tbb::blocked_range<int>& r) {
    SibsonQuery query(t);
    std::vector<NeighborWeight> row;
    for (int v = r.begin(); v < r.end(); ++v) {
      if (!which.empty() && !which[v]) continue;
      query.compute(vertices[v], row);
      visit(v, row);
    }
  });
}

}  // namespace handrig
