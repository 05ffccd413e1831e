#pragma once
// The skin on the GPU: triangles (uploaded when the topology changes), positions and normals
// (when the positions change), heat values (with the positions). Attribute locations: 0 position,
// 1 normal, 2 heat (constant 0 when there is no heat map), 3 uv (constant (0, 0) when none).
#include <array>
#include <cstdint>
#include <vector>
#include <span>
#include <utility>

#include <glad/gl.h>

#include <glm/glm.hpp>

#include "render/gl_objects.h"

namespace handrig::render {

class SkinBuffers {
 public:
  explicit SkinBuffers(const GladGLContext& gl);

  /// Uploads F triangles over V slots, vertex `vertex_at[s]` in slot s (a permutation of the V
  /// vertices; every per-vertex upload below is given in the mesh's order and placed by it);
  /// positions must follow before drawing.
  void set_topology(std::span<const std::array<int, 3>> triangles, std::span<const std::uint32_t> vertex_at);
  /// Uploads V positions (cm) and V unit normals.
  void update_positions(std::span<const glm::dvec3> positions, std::span<const std::array<float, 3>> normals);
  /// The same for the slots `slots` only (ascending, each < V): runs of nearby slots sent with
  /// glBufferSubData, the few unchanged ones between them sent again.
  void update_positions_at(std::span<const glm::dvec3> positions, std::span<const std::array<float, 3>> normals,
                           std::span<const std::uint32_t> slots);
  /// The runs update_positions_at() sent last time (for tests and timings).
  std::size_t runs_sent() const { return runs_sent_; }
  /// Uploads V heat values, or turns the heat attribute off (constant 0) when empty.
  void update_heat(std::span<const float> heat);
  /// Uploads V texture coordinates, or turns the uv attribute off (constant (0, 0)) when empty.
  void update_uvs(std::span<const std::array<float, 2>> uvs);
  /// Draws the triangles (the program must be in use): all, or the runs [first, first + count).
  void draw() const;
  void draw(std::span<const std::pair<std::size_t, std::size_t>> runs) const;

  std::size_t vertex_count() const { return vertex_count_; }

 private:
  const GladGLContext& gl_;
  GlVertexArray vao_;
  GlBuffer positions_, normals_, heat_, uvs_, indices_;
  std::size_t vertex_count_ = 0;
  GLsizei index_count_ = 0;
  std::vector<std::uint32_t> vertex_at_;
  std::vector<float> scratch_, scratch_normals_;
  /// Slots [first, first + count) of the positions and normals.
  void send(std::span<const glm::dvec3> positions, std::span<const std::array<float, 3>> normals, std::size_t first, std::size_t count);
  std::size_t runs_sent_ = 0;
};

}  // namespace handrig::render
