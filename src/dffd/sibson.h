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
  SibsonStatus compute(const glm::dvec3& x, std::vector<NeighborWeight>& out);
  /// The natural neighbours of `x` without their coordinates: the points of the cells whose
  /// circumspheres hold x (Watson's conflict region, decided as compute() decides it), written to
  /// `out` ascending; the one point for AtPoint, none when Outside.
  SibsonStatus neighbors(const glm::dvec3& x, std::vector<int>& out);

  /// Queries so far that were too close to degenerate for the fast decomposition and took the
  /// robust one (for benchmarks and tests).
  std::size_t fallback_count() const { return fallbacks_; }

 private:
  const TetMesh& t_;
  int hint_ = 0;
  std::uint32_t epoch_ = 0;        // cells and facets
  std::uint32_t point_epoch_ = 0;  // the accumulator
  std::uint64_t rng_ = 0x9E3779B97F4A7C15ull;
  struct CellMark {
    std::uint32_t stamp = 0;  // == epoch_: tested this query
    int local = -1;           // its index in conflict_, or -1 if not in the conflict region
  };
  std::vector<CellMark> marks_;
  // The edge walk's boundary facets, by conflict cell (index in conflict_) and facet: the new
  // Voronoi vertex, and whether it is computed yet.
  std::vector<glm::dvec3> facet_center_;
  std::vector<std::uint8_t> facet_state_;
  std::size_t fallbacks_ = 0;
  std::vector<std::uint32_t> point_stamp_;
  std::vector<int> point_slot_;
  std::vector<int> conflict_;
  std::vector<NeighborWeight> acc_;

  void next_epoch();
  // Locates x and fills conflict_ (Inside), or sets `at_point` (AtPoint).
  SibsonStatus find_conflict_region(const glm::dvec3& x, int& at_point);
  int locate(const glm::dvec3& x, bool& outside);
  void test_cell(int cell, const glm::dvec3& x);
  bool in_region(int cell) const { return marks_[cell].stamp == epoch_ && marks_[cell].local >= 0; }
  const glm::dvec3& new_center(int cell, int facet, const glm::dvec3& x);
  bool watson_volumes(const glm::dvec3& x);
  void edge_walk_volumes(const glm::dvec3& x);
  void clear_accumulator();
  void add(int point, double volume) {
    if (point_stamp_[point] != point_epoch_) {
      point_stamp_[point] = point_epoch_;
      point_slot_[point] = static_cast<int>(acc_.size());
      acc_.push_back({point, 0.0});
    }
    acc_[point_slot_[point]].u += volume;
  }
};

/// One-off: coordinates of `x` among `points` (builds a triangulation; use SibsonQuery for many).
std::vector<NeighborWeight> sibson_coordinates(std::span<const glm::dvec3> points, const glm::dvec3& x);

}  // namespace handrig
