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

  /// Uploads F triangles over V vertices; positions must follow before drawing.
  void set_topology(std::span<const std::array<int, 3>> triangles, std::size_t vertex_count);
  /// Uploads V positions (cm) and V unit normals.
  void update_positions(std::span<const glm::dvec3> positions, std::span<const std::array<float, 3>> normals);
  /// The same for the vertices `vertices` only (ascending, each < V): runs of nearby vertices
  /// sent with glBufferSubData, the few unchanged ones between them sent again.
  void update_positions_at(std::span<const glm::dvec3> positions, std::span<const std::array<float, 3>> normals,
                           std::span<const std::uint32_t> vertices);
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
  std::vector<float> scratch_;
  std::size_t runs_sent_ = 0;
};

}  // namespace handrig::render
