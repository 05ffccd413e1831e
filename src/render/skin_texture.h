#pragma once
// A mesh file's base-colour texture (MeshFileInfo::base_colour, decoded RGBA8, row 0 at the top)
// as the image the skin is drawn with (render::Skin::texture).
#include <memory>

#include "mesh/mesh_file.h"
#include "render/image.h"

namespace handrig::render {

/// The file's base-colour texture as an Image; null when the file has none or the mesh has no uvs
/// (nothing to map it with).
std::shared_ptr<const Image> base_colour_texture(const MeshFile& file);

}  // namespace handrig::render
