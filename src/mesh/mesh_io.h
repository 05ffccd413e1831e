#pragma once
// Mesh files: OBJ, OFF, PLY and STL, chosen by the file's extension (case-insensitive), and the
// formats other layers register readers for (src/exchange: glTF, FBX, Collada, ...).
#include <functional>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_file.h"

namespace handrig {

/// What a reader is asked for: the mesh called `mesh_name` in a file that holds several (empty:
/// the file's skinned mesh, or its only one).
struct MeshReadOptions {
  std::string mesh_name;
};

/// A reader for one more format: returns the mesh of the file at `path` (already found to exist)
/// and what the file says about it,
/// throwing InputError naming the file and the element on bad input. read_mesh then runs the
/// checks every mesh read gets (not empty, finite, manifold once seams are welded).
using MeshFormatReader = std::function<MeshFile(const std::string& path, const MeshReadOptions& options)>;

/// Registers `reader` for the extensions `extensions` (lower case, with the dot: ".glb"), which
/// read_mesh and mesh_extensions() then know. Not thread-safe: register at start-up, before any read.
void register_mesh_format(const std::vector<std::string>& extensions, MeshFormatReader reader);
/// Every extension read_mesh takes, built-in first.
std::vector<std::string> mesh_extensions();

/// Reads the triangle mesh in the file at `path`.
///
/// - Vertices keep the file's order (rig files index them). STL stores no shared vertices: equal
///   corner positions are merged into one vertex, numbered in order of first appearance.
/// - Polygons are fan-triangulated from their first corner: corners (p0, ..., pn-1) become the
///   triangles (p0, pk, pk+1) for k = 1 .. n-2, in that order, keeping the polygon's orientation.
/// - OBJ: positions are exact doubles; `vt` and `vn` are carried per corner into Mesh::uvs /
///   uv_triangles and Mesh::normals / normal_triangles (each present on every face or absent).
///   OFF (ASCII; binary OFF is refused): exact doubles. PLY (ASCII or binary): each property at
///   its declared precision. STL (ASCII or binary): float precision. Formats other than OBJ give
///   no uvs or normals. Every number keeps the rule of dffd/number_limits.h (finite, at most 1e12
///   in magnitude), every count is checked against the bytes there, and only regular files of at
///   most kMaxMeshBytes are read (mesh/input_file.h).
/// - The mesh may be open (have boundary edges) but must be manifold and consistently oriented:
///   OpenMesh would otherwise silently duplicate vertices, which would renumber the mesh.
///
/// Throws InputError, with a message naming the file, when the file is missing or unreadable,
/// has an unknown extension, is malformed, has no vertices or no faces, a non-finite number, a
/// face with a repeated or missing vertex, or is non-manifold.
/// Registered formats (register_mesh_format) get `options`; the built-in ones hold one mesh and
/// refuse a `mesh_name`.
Mesh read_mesh(const std::string& path, const MeshReadOptions& options = {});
/// read_mesh with what the file says about the mesh (empty info for the built-in formats).
MeshFile read_mesh_file(const std::string& path, const MeshReadOptions& options = {});

/// The mesh in `bytes`, a file in the format of `extension` (".obj", ".off", ".ply", ".stl",
/// case-insensitive) that messages call `path`; read_mesh without the file system.
Mesh parse_mesh(const std::string& bytes, const std::string& extension, const std::string& path);

/// Writes `mesh` to `path` in the format of its extension (.obj, .off, .ply, .stl), keeping the
/// vertex order and the triangles. OBJ gets exact (shortest round-trip) decimal coordinates and
/// the uvs and normals when present (`f v/vt/vn`). OFF, PLY (both ASCII) and STL (binary) are
/// written by OpenMesh, which rounds coordinates to float, and drop uvs and normals.
///
/// The file is replaced atomically: written to a temporary file in the same folder, flushed to
/// disk, then renamed over `path`. Throws InputError naming the file when the extension is
/// unknown, the mesh has out-of-range indices or non-finite numbers, OpenMesh cannot store the
/// mesh (non-manifold, for OFF/PLY/STL), or the file cannot be written; `path` is then unchanged.
void write_mesh(const std::string& path, const Mesh& mesh);

}  // namespace handrig
