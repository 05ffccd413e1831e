#include "render/skin_texture.h"

namespace handrig::render {

std::shared_ptr<const Image> base_colour_texture(const MeshFileInfo::Image* image, const Mesh& mesh) {
  if (!image || mesh.uvs.empty()) return nullptr;
  const std::size_t bytes = static_cast<std::size_t>(image->width) * static_cast<std::size_t>(image->height) * 4;
  if (image->width <= 0 || image->height <= 0 || image->rgba.size() != bytes) return nullptr;
  auto out = std::make_shared<Image>(image->width, image->height);
  out->rgba.assign(image->rgba.begin(), image->rgba.end());
  return out;
}

}  // namespace handrig::render
