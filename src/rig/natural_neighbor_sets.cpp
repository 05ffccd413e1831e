#include "rig/natural_neighbor_sets.h"

#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "dffd/delaunay.h"

namespace handrig {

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
    SibsonQuery query(t);
    std::vector<int> nodes;
    for (int v = r.begin(); v < r.end(); ++v) {
      if (!which.empty() && !which[v]) continue;
      query.neighbors(vertices[v], nodes);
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
