#pragma once
// The skin's triangles in spatial chunks, so that a frame redrawing only some pixels (DamageRect)
// sends only the triangles that can reach them: triangles ordered along a Morton curve of their
// centroids (as the topology is uploaded), cut into runs of kTrianglesPerChunk; each frame the
// runs whose (posed) bounding box's image meets the damaged pixels are drawn. The boxes are kept
// between frames and recomputed for the chunks holding moved vertices. No GL.
#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "render/damage_rect.h"

namespace handrig::render {

class SkinChunks {
 public:
  static constexpr std::size_t kTrianglesPerChunk = 256;

  /// Orders `triangles` (over `positions`, V vertices) and cuts them into chunks, their boxes at
  /// `positions`.
  void build(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles);
  /// The boxes again for new `positions` (the same V): all of them, or (moved_at) those of the
  /// chunks holding the triangles `triangles` (indices into the triangles given to build()).
  void move_all(std::span<const glm::dvec3> positions);
  void moved_at(std::span<const glm::dvec3> positions, std::span<const std::uint32_t> triangles);
  /// The triangles in chunk order, over the mesh's vertex numbers.
  std::span<const std::array<int, 3>> ordered() const { return ordered_; }
  /// The vertices renumbered in the order the chunks first use them (those in no triangle last),
  /// so that a chunk's vertices, and the vertices a drag moves, lie together in the GPU's
  /// buffers: `vertex_at()[slot]` is the mesh vertex in that slot, `slot_of()[v]` the slot of v.
  std::span<const std::uint32_t> vertex_at() const { return vertex_at_; }
  std::span<const std::uint32_t> slot_of() const { return slot_of_; }
  /// ordered() over the slots: what goes into the index buffer.
  std::vector<std::array<int, 3>> slotted() const;
  /// The runs of triangles [first, first + count) of the chunks whose bounding box (at the last
  /// positions given), projected with `view_projection` on a `width` x `height` target and
  /// grown by `margin` pixels, meets `rect`; adjacent chunks merged into one run. A chunk reaching
  /// behind the near plane is always drawn.
  std::vector<std::pair<std::size_t, std::size_t>> runs_meeting(const glm::mat4& view_projection, int width, int height,
                                                                const PixelRect& rect, int margin) const;

 private:
  void bound(std::span<const glm::dvec3> positions, std::size_t chunk);
  std::vector<std::array<int, 3>> ordered_;
  std::vector<std::uint32_t> vertex_at_, slot_of_;
  std::vector<std::uint32_t> chunk_of_;  ///< per triangle given to build(): its chunk
  std::vector<std::array<glm::vec3, 2>> boxes_;  ///< per chunk: lo, hi
  std::vector<std::uint8_t> stale_;  ///< scratch, per chunk
  std::vector<std::uint32_t> stale_list_;
};

/// The pixels both rectangles hold.
bool meet(const PixelRect& a, const PixelRect& b);

}  // namespace handrig::render
