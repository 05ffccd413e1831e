#pragma once
// A spatial index of mesh vertices for ball queries (which vertices an edit can affect). CGAL's
// kd-tree inside.
#include <memory>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace handrig {

class VertexIndex {
 public:
  explicit VertexIndex(std::span<const glm::dvec3> vertices);
  ~VertexIndex();
  VertexIndex(VertexIndex&&) noexcept;
  VertexIndex& operator=(VertexIndex&&) noexcept;

  /// Appends to `out` every vertex within distance sqrt(squared_radius) of `center`, and possibly a
  /// few just outside it (the query is widened by a relative 1e-9 so nothing on the sphere is missed).
  void in_ball(const glm::dvec3& center, double squared_radius, std::vector<int>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace handrig
