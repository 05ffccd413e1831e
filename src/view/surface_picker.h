#pragma once
// The first hit of a ray on a triangle mesh (the skin, rest or deformed), through CGAL's AABB
// tree (kept inside surface_picker.cpp: no CGAL type here).
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.h"
#include "view/projection.h"

namespace handrig::view {

/// Where a ray first meets the surface.
struct SurfaceHit {
  int triangle = -1;                   ///< index into the triangles
  std::array<double, 3> barycentric{};  ///< weights of the triangle's corners 0, 1, 2; >= 0, sum 1
  glm::dvec3 point;                          ///< the hit, world units; = sum of barycentric[k] * corner k
  double distance = 0;                 ///< along the ray from its origin, cm
};

/// Ray queries on one mesh topology (the triangles never change; positions may, every frame).
/// Built once per topology; `update_positions` rebuilds the tree for the new positions (a few
/// milliseconds for 100k triangles). Degenerate (zero-area) triangles are never hit.
class SurfacePicker {
 public:
  /// `triangles` index `positions` (V vertices, cm); an index outside [0, V) throws
  /// std::invalid_argument.
  SurfacePicker(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles);
  explicit SurfacePicker(const Mesh& mesh);
  ~SurfacePicker();
  SurfacePicker(SurfacePicker&&) noexcept;
  SurfacePicker& operator=(SurfacePicker&&) noexcept;

  /// New positions for the same V vertices (a deformed skin); a different count throws
  /// std::invalid_argument.
  void update_positions(std::span<const glm::dvec3> positions);

  /// The nearest intersection of `ray` with the surface, or nullopt when it misses.
  std::optional<SurfaceHit> first_hit(const Ray& ray) const;

  std::size_t vertex_count() const;
  std::size_t triangle_count() const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

/// One-off query: builds a picker and casts one ray. Prefer a SurfacePicker for repeated clicks.
std::optional<SurfaceHit> pick_surface(const Ray& ray, std::span<const glm::dvec3> positions,
                                       std::span<const std::array<int, 3>> triangles);

}  // namespace handrig::view
