#pragma once
// Sibson (natural-neighbour) coordinates of query points in a Delaunay tetrahedralisation
// (DESIGN.md §2): u_i(x) = volume x's new Voronoi cell takes from p_i's, over the new cell's volume.
#include <cstdint>
#include <span>
#include <vector>

#include "dffd/tet_mesh.h"

namespace handrig {

/// One natural neighbour of a query: point index and its coordinate.
struct NeighborWeight {
  int id;
  double u;
};

enum class SibsonStatus {
  Inside,   ///< strictly inside the hull: coordinates computed
  AtPoint,  ///< exactly on point `id`: u = 1 there
  Outside,  ///< outside the convex hull or exactly on it: no coordinates
};

/// Repeated queries against one TetMesh. Holds per-query scratch (flat, stamped arrays) and the
/// last cell found as the next walk's start, so consecutive nearby queries are cheap. Not shared
/// between threads: give each thread its own; any number may read one TetMesh at once.
class SibsonQuery {
 public:
  explicit SibsonQuery(const TetMesh& tets);

  /// Coordinates of `x`, written to `out` sorted by point index (u > 0, sum 1). `out` is empty
  /// when the result is Outside.
  SibsonStatus compute(const Vec3& x, std::vector<NeighborWeight>& out);

  /// Cells whose circumsphere contains the last query strictly (its conflict region).
  std::span<const int> conflict_cells() const { return conflict_; }

 private:
  const TetMesh& t_;
  int hint_ = 0;
  std::uint32_t epoch_ = 0;
  std::uint64_t rng_ = 0x9E3779B97F4A7C15ull;
  std::vector<std::uint32_t> cell_stamp_;  // == epoch_: tested this query
  std::vector<std::uint8_t> cell_conflict_;
  std::vector<std::uint32_t> facet_stamp_;  // new circumcentre of (cell, facet) cached this query
  std::vector<Vec3> facet_center_;
  std::vector<std::uint32_t> point_stamp_;
  std::vector<int> point_slot_;
  std::vector<int> conflict_;
  std::vector<NeighborWeight> acc_;

  void next_epoch();
  int locate(const Vec3& x, bool& outside);
  bool in_conflict(int cell, const Vec3& x);
  const Vec3& new_center(int cell, int facet, const Vec3& x);
  void add(int point, double volume);
};

/// One-off: coordinates of `x` among `points` (builds a triangulation; use SibsonQuery for many).
std::vector<NeighborWeight> sibson_coordinates(std::span<const Vec3> points, const Vec3& x);

}  // namespace handrig
