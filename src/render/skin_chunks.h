#pragma once
// The skin's triangles in spatial chunks, so that a frame redrawing only some pixels (DamageRect)
// sends only the triangles that can reach them: triangles ordered along a Morton curve of their
// centroids (as the topology is uploaded), cut into runs of kTrianglesPerChunk; each frame the
// runs whose (posed) bounding box's image meets the damaged pixels are drawn. No GL.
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

  /// Orders `triangles` (over `positions`, V vertices) and cuts them into chunks.
  void build(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles);
  /// The triangles in chunk order: what goes into the index buffer.
  std::span<const std::array<int, 3>> ordered() const { return ordered_; }
  /// The runs of triangles [first, first + count) of the chunks whose bounding box at `positions`
  /// (the same V vertices), projected with `view_projection` on a `width` x `height` target and
  /// grown by `margin` pixels, meets `rect`; adjacent chunks merged into one run. A chunk reaching
  /// behind the near plane is always drawn.
  std::vector<std::pair<std::size_t, std::size_t>> runs_meeting(std::span<const glm::dvec3> positions,
                                                                const glm::mat4& view_projection, int width,
                                                                int height, const PixelRect& rect, int margin) const;

 private:
  std::vector<std::array<int, 3>> ordered_;
};

/// The pixels both rectangles hold.
bool meet(const PixelRect& a, const PixelRect& b);

}  // namespace handrig::render
