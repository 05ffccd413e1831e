#pragma once
// The 3D Delaunay triangulation of a DFFD's nodes (cage corners, then control points), kept alive
// so that control points can be inserted, removed and moved with local updates. CGAL inside.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dffd/tet_mesh.h"

namespace handrig {

/// A ball, for "which mesh vertices lie inside the circumsphere of a changed tetrahedron".
struct Sphere {
  glm::dvec3 center;
  double squared_radius = 0;
};

/// What an edit changed: the circumspheres of the tetrahedra incident to the point inserted, removed
/// or moved (before and after a move). A query point's natural-neighbour coordinates change exactly
/// when the edited point is one of its natural neighbours (before or after), that is when it lies
/// in one of those spheres: the other cells the edit destroys or creates do not change them (the
/// Voronoi cell of a query point that does not touch the edited point's is the same, and so are
/// the volumes it takes from the others). `global` when the convex hull changed (an infinite cell
/// was involved): then anything may have changed.
struct Change {
  bool global = false;
  std::vector<Sphere> spheres;
};

/// Throws InputError unless `points` can be triangulated in 3D: at least 4, finite, no two at one
/// place (both named by `labels`), not all in one plane.
void check_triangulable(std::span<const glm::dvec3> points, const std::vector<std::string>& labels);

class Delaunay {
 public:
  /// Triangulates `points`. Throws InputError if there are fewer than 4, if they do not span 3D,
  /// or if two coincide (both indices named); `labels[i]` names point i in those messages.
  Delaunay(std::span<const glm::dvec3> points, const std::vector<std::string>& labels);
  ~Delaunay();
  Delaunay(Delaunay&&) noexcept;
  Delaunay& operator=(Delaunay&&) noexcept;

  /// The current triangulation as flat arrays, point indices as given (and as edited below).
  const TetMesh& tets() const { return tets_; }

  /// Appends a point (index = old point count). Throws InputError if it coincides with a point.
  Change insert(const glm::dvec3& p);
  /// Removes point `index`; later indices shift down by one.
  Change remove(int index);
  /// Moves point `index` to `p`. Throws InputError if `p` coincides with another point.
  Change move(int index, const glm::dvec3& p);

  /// Delaunay neighbours of point `index` (indices, ascending).
  std::vector<int> neighbors_of(int index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  TetMesh tets_;
  /// Flattens the triangulation into tets_; with `keep_unchanged`, cells not marked changed by the
  /// edit keep their spheres and planes from the previous tets_.
  void rebuild_tets(bool keep_unchanged);
};

}  // namespace handrig
