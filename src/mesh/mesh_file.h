#pragma once
// What a mesh file says about its mesh beyond the triangles (glTF, FBX: src/exchange fills it):
// the mesh's name within the file, units, up axis, base-colour texture, and the skeleton it is
// skinned to.
#include <string>
#include <utility>
#include <vector>

#include "mesh/mesh.h"

namespace handrig {

struct MeshFileInfo {
  /// The mesh's name within its file (glTF / FBX: the mesh or its node); empty for OBJ, OFF, ...
  std::string name;
  /// The unit of the positions as the file states it ("m", "cm", "mm", "in"); empty: not stated.
  std::string units;
  /// The file's up axis as it states it ("+Y", "+Z", ...); empty: not stated.
  std::string up_axis;
  /// The base-colour texture, decoded: width x height RGBA8 pixels, rows top to bottom (uv v = 1
  /// at the top row, as OBJ's); empty when the file has none.
  struct Image {
    int width = 0, height = 0;
    std::vector<unsigned char> rgba;  ///< width * height * 4 bytes
  } base_colour;
  /// The skeleton the file skins the mesh to, as the file has it: joint names, parents (index in
  /// this list, -1 for none), rest positions in mesh units and coordinates. Empty when none.
  struct Joint {
    std::string name;
    int parent = -1;
    glm::dvec3 position;
  };
  std::vector<Joint> joints;
  /// The file's skin weights, one list per vertex of the mesh (the file's order): (index in
  /// `joints`, weight) as the file has them (glTF: JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1;
  /// Assimp: the bones' vertex weights), zero weights left out. Empty when the mesh is not skinned.
  std::vector<std::vector<std::pair<int, double>>> skin_weights;
};

/// A mesh with what its file says about it.
struct MeshFile {
  Mesh mesh;
  MeshFileInfo info;
};

}  // namespace handrig
