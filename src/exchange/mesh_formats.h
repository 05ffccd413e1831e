#pragma once
// The mesh formats src/exchange reads, registered with src/mesh's read_mesh (mesh_io.h): glTF 2.0
// (.glb, .gltf) through tinygltf, and FBX, Collada and the other formats Assimp reads well through
// Assimp. Every program that reads meshes calls register_exchange_formats() once at start-up;
// after it, read_mesh (and so the rig files, DFFD jobs, autorig and the editor) takes these files.
#include <string>

#include "mesh/mesh.h"
#include "mesh/mesh_io.h"

namespace handrig::exchange {

/// Registers the readers below with read_mesh. Idempotent.
void register_exchange_formats();

/// glTF 2.0, binary (.glb) or JSON (.gltf, with its buffers and images beside it). Takes the node
/// with a skinned mesh (or the only mesh; `options.mesh_name`: the mesh or node of that name), all
/// its triangle primitives in file order; positions are posed by the file's bind (skinned: the sum
/// of joint matrices times inverse bind matrices; not skinned: the node's world transform), normals
/// by the inverse transpose; uvs flipped to OBJ's convention (v up); the first primitive's
/// base-colour texture decoded. Info: units "m", up_axis "+Y" (glTF's); joints: the skin's
/// joints at their world rest positions, each joint's parent the nearest ancestor node that is a
/// joint. Throws InputError as `hand.glb: /meshes/0/primitives/1: what` on malformed or unusable
/// data: no triangles, a skin without joints, non-finite numbers, indices out of range, accessors
/// out of their buffers, a missing external buffer, several skinned meshes and no name to choose.
MeshFile read_gltf(const std::string& path, const MeshReadOptions& options);

/// FBX, Collada and the like through Assimp: the node with a skinned mesh (or the only node with
/// meshes; `options.mesh_name` picks by node or mesh name), its meshes concatenated; node transforms
/// applied. FBX: the info's units from the file's UnitScaleFactor (centimetres per unit: 1 "cm", 100
/// "m", 0.1 "mm", 2.54 "in"; another factor is converted to centimetres), up_axis from UpAxis.
/// Collada: Assimp converts to metres and Y up. Info joints: the skin's bones (and their unweighted
/// descendants, such as tip joints) at their bind positions. Throws InputError naming the file and
/// the node or mesh.
MeshFile read_with_assimp(const std::string& path, const MeshReadOptions& options);

}  // namespace handrig::exchange
