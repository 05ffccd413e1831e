#include "exchange/mesh_formats.h"

namespace handrig::exchange {

void register_exchange_formats() {
  register_mesh_format({".glb", ".gltf"}, read_gltf);
  // What Assimp reads with skins and names intact; others (3ds, x, ...) would mostly lose them.
  register_mesh_format({".fbx", ".dae", ".3mf", ".x3d"}, read_with_assimp);
}

}  // namespace handrig::exchange
