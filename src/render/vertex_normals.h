#pragma once
// Vertex normals of a triangle mesh, recomputed from (deformed) positions every frame: all of them,
// or (IncrementalNormals) only where the skin moved since the previous frame, in parallel (TBB).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace handrig::render {

/// Area-weighted vertex normals: each vertex's is the normalised sum of the cross products
/// (b - a) x (c - a) of its triangles (twice their area times their unit normal), so it points
/// outwards for counter-clockwise triangles. A vertex in no triangle, or only in degenerate ones,
/// gets (0, 0, 1). V unit vectors as floats, ready to upload.
std::vector<std::array<float, 3>> area_weighted_normals(std::span<const glm::dvec3> positions,
                                                        std::span<const std::array<int, 3>> triangles);

/// The same normals kept from frame to frame: update() recomputes the triangles that have a vertex
/// whose position changed since the previous update, and the normals of those triangles' vertices,
/// summing each vertex's triangles in the order area_weighted_normals does, so the result equals
/// it bit for bit (when more than an eighth of the vertices moved, it recomputes everything, in
/// the same order). Costs about 150 bytes a vertex between frames (previous positions, triangle
/// normals, vertex-to-triangle lists).
class IncrementalNormals {
 public:
  /// The normals of `positions` (V entries; triangles index them). A different V or triangle count
  /// than the previous call, or `topology_changed`, recomputes everything.
  std::span<const std::array<float, 3>> update(std::span<const glm::dvec3> positions,
                                               std::span<const std::array<int, 3>> triangles,
                                               bool topology_changed = false);
  /// The same when the caller knows which vertices moved since the previous update (or
  /// update_at): `moved` (any order, each once, < V) are the only ones whose positions differ,
  /// and no vertex is compared. Same V and triangle count as before, else everything is
  /// recomputed. Bit for bit the normals update() gives.
  std::span<const std::array<float, 3>> update_at(std::span<const glm::dvec3> positions,
                                                  std::span<const std::array<int, 3>> triangles,
                                                  std::span<const std::uint32_t> moved);
  /// Vertices whose normal the last update() recomputed.
  std::size_t recomputed() const { return recomputed_; }
  /// Those vertices (ascending) when the last update recomputed only some; empty when it
  /// recomputed all of them (recomputed() is then V).
  std::span<const std::uint32_t> renormed() const { return renormed_all_ ? std::span<const std::uint32_t>() : std::span<const std::uint32_t>(dirty_); }
  /// The triangles of vertex `v` (ascending), as of the last update().
  std::span<const std::uint32_t> triangles_of(std::uint32_t v) const {
    return std::span<const std::uint32_t>(faces_of_).subspan(first_face_[v], first_face_[v + 1] - first_face_[v]);
  }

 private:
  std::vector<glm::dvec3> previous_;
  std::vector<glm::dvec3> face_;
  std::vector<std::uint32_t> first_face_;  // V + 1: vertex v's triangles are faces_of_[first_face_[v] ..]
  std::vector<std::uint32_t> faces_of_;    // ascending per vertex
  std::vector<std::uint32_t> dirty_, faces_;   // scratch: vertices, triangles
  std::vector<std::uint8_t> mark_, face_mark_;  // scratch, per vertex and per triangle
  std::vector<std::array<float, 3>> normals_;
  std::size_t recomputed_ = 0;
  bool renormed_all_ = true;

  /// Recomputes the triangles of `dirty_` (the moved vertices) and their corners' normals.
  void renormalise(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles);
  void all_anew(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles);
  void rebuild(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles);
  void normal_of(std::uint32_t v);
};

}  // namespace handrig::render
