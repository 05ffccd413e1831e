#pragma once
// Internal to src/mesh: what the format readers and writers (obj_format.cpp, off_format.cpp,
// openmesh_format.cpp) and the checks (mesh_checks.cpp) share with the dispatch in mesh_io.cpp.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dffd/error.h"
#include "mesh/input_file.h"
#include "mesh/mesh.h"

namespace handrig::mesh_io_detail {

/// Throws InputError `PATH: what`; bytes of the file quoted in `what` are shown printable (\xNN).
[[noreturn]] inline void fail(const std::string& path, const std::string& what) {
  throw InputError(path + ": " + printable(what));
}

/// Where each triangle came from, for messages: its polygon's number in the file (0-based) and,
/// for text formats parsed here, that polygon's line.
struct Origins {
  std::vector<int> face_of_triangle;
  std::vector<int> line_of_face;

  std::string describe(std::size_t triangle) const {
    const int face = face_of_triangle[triangle];
    if (!line_of_face.empty()) return "the face on line " + std::to_string(line_of_face[face]);
    return "face " + std::to_string(face) + " (counting from 0)";
  }
};

/// Appends the fan (p0, pk, pk+1), k = 1 .. n-2, of one polygon.
void fan_triangulate(const std::vector<int>& corners, std::vector<std::array<int, 3>>& out);

/// A vertex that `corners` lists twice, if any (O(n log n): a face may have millions of corners).
std::optional<int> repeated_corner(const std::vector<int>& corners);

/// Appends one polygon's fan to `mesh.triangles` and records where it came from.
void add_polygon(const std::vector<int>& corners, int line, Mesh& mesh, Origins& origins);

// ---- Formats ------------------------------------------------------------------------------------

/// PLY, ASCII or binary (ply_format.cpp): vertex x, y, z and face vertex_indices; other elements
/// and properties are read past.
Mesh read_ply(const std::string& path, const std::string& bytes, Origins& origins);
/// STL, ASCII or binary (stl_format.cpp): equal corners merged in order of first appearance.
Mesh read_stl(const std::string& path, const std::string& bytes, Origins& origins);

/// OBJ (obj_format.cpp): `v`, `vt`, `vn` and `f`; everything else is ignored.
Mesh read_obj(const std::string& path, const std::string& text, Origins& origins);
/// OBJ text: shortest decimal form that reads back as the same double, independent of locale.
std::string obj_text(const Mesh& mesh);

/// ASCII OFF (off_format.cpp); binary OFF is refused.
Mesh read_ascii_off(const std::string& path, const std::string& text, Origins& origins);

/// `mesh` as OFF, PLY or STL bytes (`ext` is ".off", ".ply" or ".stl"), written by OpenMesh.
std::string openmesh_bytes(const std::string& path, const Mesh& mesh, const std::string& ext);
/// Fails unless OpenMesh's halfedge structure takes every triangle: none degenerate, no
/// non-manifold edge or vertex, no orientation opposite to a neighbour's.
void check_manifold(const std::string& path, const Mesh& mesh, const Origins& origins);
/// check_manifold's verdict, found in parallel (mesh_checks.cpp) when every index is in range, no
/// triangle repeats a corner, every directed edge occurs once and every vertex lies in one fan
/// (then OpenMesh takes every triangle); only a mesh that fails that is built in OpenMesh, for the
/// first triangle it cannot add.
void check_manifold_fast(const std::string& path, const Mesh& mesh, const Origins& origins);

// ---- Checks shared by all formats (mesh_checks.cpp) ---------------------------------------------

/// Fails when a position, uv or normal is not finite; `consequence` ends the message.
void check_finite(const std::string& path, const Mesh& mesh, const std::string& consequence);
/// What every mesh read must be: not empty, finite and manifold.
void check_read_mesh(const std::string& path, const Mesh& mesh, const Origins& origins);
/// What a mesh must be to be written: indices in range, per-corner data on every triangle, finite.
void check_writable(const std::string& path, const Mesh& mesh);

}  // namespace handrig::mesh_io_detail
