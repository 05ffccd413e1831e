#pragma once
// A triangle mesh as handrig keeps it: positions in the file's vertex order (rig files index them),
// triangles, and the OBJ extras (texture coordinates, normals) carried through to OBJ output.
#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace handrig {

struct Mesh {
  std::vector<glm::dvec3> positions;               ///< V vertices, mesh units
  std::vector<std::array<int, 3>> triangles;  ///< F triangles, counter-clockwise seen from outside

  /// Optional per-corner texture coordinates: uv_triangles[f][k] indexes uvs for corner k of face
  /// f. Both empty when the input had none.
  std::vector<std::array<double, 2>> uvs;
  std::vector<std::array<int, 3>> uv_triangles;
  /// Optional per-corner normals, as uvs.
  std::vector<glm::dvec3> normals;
  std::vector<std::array<int, 3>> normal_triangles;

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t face_count() const { return triangles.size(); }
};

}  // namespace handrig
