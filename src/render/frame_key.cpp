#include "render/frame_key.h"

namespace handrig::render {

void make_frame_key(const Scene& scene, const glm::mat4& view, const glm::mat4& projection,
                    int width, int height, FrameKey& key) {
  key.width = width;
  key.height = height;
  key.view = view;
  key.projection = projection;
  key.display = scene.display;
  key.grid = scene.grid;
  const Skin& s = scene.skin;
  key.has_skin = scene.display.skin && !s.triangles.empty() && !s.positions.empty();
  key.topology_version = s.topology_version;
  key.positions_version = s.positions_version;
  key.vertex_count = s.positions.size();
  key.triangle_count = s.triangles.size();
  key.heat_count = s.heat.size();
  key.texture = scene.display.texture && s.uvs.size() == s.positions.size() ? s.texture.get() : nullptr;
  overlay_instances(scene, key.overlays);
}

bool same_picture(const FrameKey& next, const FrameKey& last) {
  // The skin's positions size the grid even when the skin is hidden.
  if (next.vertex_count > 0 && (next.topology_version == 0 || next.positions_version == 0)) return false;
  return next == last;
}

}  // namespace handrig::render
