#pragma once
// What a frame is drawn from, to tell whether the next frame would be the same picture
// (Renderer::draw_if_changed): size, camera matrices, display and grid settings, the skin's
// versions and sizes, and the overlays as drawn. No GL.
#include <array>
#include <cstdint>

#include <glm/mat4x4.hpp>

#include "render/overlay_instances.h"
#include "render/scene.h"

namespace handrig::render {

struct FrameKey {
  int width = 0, height = 0;
  glm::mat4 view{0.0f}, projection{0.0f};  ///< as uploaded
  Display display;
  Grid grid;
  bool has_skin = false;  ///< the skin is drawn (shown and not empty)
  std::uint64_t topology_version = 0, positions_version = 0;
  std::size_t vertex_count = 0, triangle_count = 0, heat_count = 0;
  const Image* texture = nullptr;  ///< the skin's texture drawn, null for none
  OverlayInstances overlays;
  friend bool operator==(const FrameKey&, const FrameKey&) = default;
};

/// Refills `key` (keeping its storage) for `scene` drawn with these matrices at this size.
void make_frame_key(const Scene& scene, const glm::mat4& view, const glm::mat4& projection,
                    int width, int height, FrameKey& key);

/// True when a frame of `next` would repeat the one drawn from `last`: equal keys, and skin
/// versions that are known, non-zero, if it has any vertices (an unknown version may hide any change).
bool same_picture(const FrameKey& next, const FrameKey& last);

}  // namespace handrig::render
