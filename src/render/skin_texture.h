#pragma once
// A mesh file's base-colour texture (MeshFileInfo::base_colour, decoded RGBA8, row 0 at the top)
// as the image the skin is drawn with (render::Skin::texture).
#include <memory>

#include "mesh/mesh_file.h"
#include "render/image.h"

namespace handrig::render {

/// A file's base-colour texture (`image`, null for none) as an Image for `mesh`; null when there is
/// none or the mesh has no uvs (nothing to map it with).
std::shared_ptr<const Image> base_colour_texture(const MeshFileInfo::Image* image, const Mesh& mesh);

}  // namespace handrig::render
