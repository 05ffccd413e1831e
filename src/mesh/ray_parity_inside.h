#pragma once
// Internal to src/mesh (behind MeshInsideTest, mesh_queries.h): point-in-solid by the parity of
// the crossings of a ray along +x with a closed mesh, the triangles binned in a grid of columns
// over the (y, z) plane. Every test is an exact predicate (CGAL's filtered orientations), so the
// answer is the exact one wherever the ray meets no edge or vertex; there it says it cannot tell
// and rays along the other axes are tried, then the caller asks another test. Built in O(triangles) time and memory (a few ints each), in parallel (TBB), the same grid whatever the threads.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace handrig::mesh_detail {

class RayParityInside {
 public:
  /// `triangles` index `positions` (checked by the caller); the mesh must be closed for the
  /// parity to mean inside (is_closed_oriented). Both are kept by reference: they must outlive it.
  RayParityInside(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles);

  /// True strictly inside, false outside or on the surface. Where the ray along +x from `p` meets
  /// an edge or a vertex of the mesh (or a triangle seen edge-on), the rays along +y and +z are
  /// tried over every triangle (O(triangles), rare); nullopt when all three meet one.
  std::optional<bool> contains(const glm::dvec3& p) const;

 private:
  int cell_of(double y, double z) const;

  std::span<const glm::dvec3> x_;
  std::span<const std::array<int, 3>> t_;
  glm::dvec3 lo_{0}, hi_{0};
  int ny_ = 1, nz_ = 1;
  double inv_h_ = 0;
  std::vector<int> first_;  ///< per cell: where its triangles start in `cells_` (ny * nz + 1)
  std::vector<int> cells_;  ///< the triangles whose (y, z) box meets each cell
};

/// True when every directed edge (a, b) of `triangles` occurs once and (b, a) occurs too: a closed
/// surface, oriented alike, on which the parity of a ray's crossings does not depend on the ray.
/// In parallel (TBB).
bool is_closed_oriented(std::size_t vertex_count, std::span<const std::array<int, 3>> triangles);

}  // namespace handrig::mesh_detail
