#pragma once
// The natural neighbours of mesh vertices among a set of nodes, found from the nodes' Delaunay
// triangulation alone (the nodes of the cells whose circumspheres hold the vertex: Watson's
// conflict region), without the Sibson volumes a freeze computes: what the auto-rig's repair pass
// asks many times (which vertex takes weight from which point), at a fraction of a freeze's cost.
// In general position these are exactly the nodes with a positive Sibson coordinate (decided by
// SibsonQuery::neighbors, as a freeze decides it).
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "dffd/sibson.h"
#include "dffd/tet_mesh.h"

namespace handrig {

class Delaunay;

class NaturalNeighborSets {
 public:
  /// Triangulates `nodes` (at least 4, spanning 3D, no two at one place: else InputError).
  explicit NaturalNeighborSets(std::span<const glm::dvec3> nodes);
  ~NaturalNeighborSets();
  NaturalNeighborSets(NaturalNeighborSets&&) noexcept;
  NaturalNeighborSets& operator=(NaturalNeighborSets&&) noexcept;

  /// Calls `visit(v, neighbours)` for every vertex v of `vertices` (positions) with `which[v]` set
  /// (empty: all), `neighbours` the node indices of v's natural neighbours, ascending, or empty
  /// when v lies outside the nodes' hull. From several threads at once (TBB), vertices in
  /// chunks of neighbouring indices: `visit` must be safe to call concurrently.
  void for_each(std::span<const glm::dvec3> vertices, std::span<const char> which,
                const std::function<void(int, std::span<const int>)>& visit) const;
  /// The same with the Sibson coordinates (sorted by node, u > 0, summing to 1; empty outside the
  /// hull): what a freeze of those vertices over these nodes computes, for a few vertices.
  void for_each_coordinates(std::span<const glm::dvec3> vertices, std::span<const char> which,
                            const std::function<void(int, std::span<const NeighborWeight>)>& visit) const;

  /// The triangulation (point indices as the nodes given).
  const TetMesh& tets() const;

 private:
  std::unique_ptr<Delaunay> dt_;
};

}  // namespace handrig
