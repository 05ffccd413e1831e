#pragma once
// A mesh's per-corner texture coordinates (Mesh::uvs, uv_triangles) as one (u, v) per vertex, the
// way the skin's vertex buffer takes them (render::Skin::uvs).
#include <array>
#include <vector>

#include "mesh/mesh.h"

namespace handrig::render {

/// V (u, v) pairs: each vertex takes the uv of the first corner on it. Exact for glTF and FBX
/// meshes, whose vertices are split wherever the uvs are (seams); an OBJ whose vertex has several
/// uvs gets the first. Empty when the mesh has no uvs, or its uv_triangles do not match its
/// triangles (count) or index past its uvs.
std::vector<std::array<float, 2>> vertex_uvs(const Mesh& mesh);

}  // namespace handrig::render
