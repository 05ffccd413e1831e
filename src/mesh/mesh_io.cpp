// Mesh files: the format is chosen by the extension. OBJ is read and written in obj_format.cpp,
// ASCII OFF is read in off_format.cpp, PLY in ply_format.cpp, STL in stl_format.cpp; OFF, PLY and
// STL are written by OpenMesh in openmesh_format.cpp.
// Every mesh read, whatever its format, is then checked as OpenMesh's halfedge structure would take
// it (check_manifold_fast: in parallel, and built in OpenMesh only when that finds a fault, for the
// first triangle OpenMesh cannot add), so no non-manifold, inconsistently oriented or renumbered
// mesh gets through.
#include "mesh/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <string>
#include <system_error>

#include "mesh/atomic_file.h"
#include "mesh/input_file.h"
#include "mesh/mesh_io_detail.h"
#include "mesh/vertex_weld.h"

namespace handrig {

using namespace mesh_io_detail;

namespace {

namespace fs = std::filesystem;

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool is_mesh_extension(const std::string& ext) {
  return ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl";
}

std::map<std::string, MeshFormatReader>& registered_formats() {
  static std::map<std::string, MeshFormatReader> formats;
  return formats;
}

std::string unknown_format(const std::string& ext, const std::vector<std::string>& all) {
  std::string use = "use ";
  for (std::size_t i = 0; i < all.size(); ++i) use += (i == 0 ? "" : i + 1 == all.size() ? " or " : ", ") + all[i];
  return ext.empty() ? "has no extension to tell its format: " + use : "unknown mesh format '" + ext + "': " + use;
}

/// A registered format's mesh: the checks of check_read_mesh, the manifold one on the welded mesh
/// (split seams make a welded mesh's patches, each of which OpenMesh would take alone).
void check_registered_mesh(const std::string& path, const Mesh& mesh) {
  if (mesh.positions.empty()) fail(path, "has no vertices");
  if (mesh.triangles.empty()) fail(path, "has no faces");
  check_finite(path, mesh, "");
  const Mesh welded = welded_mesh(mesh, weld_equal_positions(mesh.positions));
  Origins origins;
  origins.face_of_triangle.resize(welded.triangles.size());
  for (std::size_t t = 0; t < welded.triangles.size(); ++t) origins.face_of_triangle[t] = static_cast<int>(t);
  check_manifold_fast(path, welded, origins);
}

}  // namespace

void register_mesh_format(const std::vector<std::string>& extensions, MeshFormatReader reader) {
  for (const std::string& ext : extensions) registered_formats()[ext] = reader;
}

std::vector<std::string> mesh_extensions() {
  std::vector<std::string> all{".obj", ".off", ".ply", ".stl"};
  for (const auto& [ext, reader] : registered_formats()) all.push_back(ext);
  return all;
}

Mesh read_mesh(const std::string& path, const MeshReadOptions& options) { return read_mesh_file(path, options).mesh; }

MeshFile read_mesh_file(const std::string& path, const MeshReadOptions& options) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) fail(path, "is a folder, not a mesh file");
  const std::string ext = lower_extension(path);
  if (const auto format = registered_formats().find(ext); format != registered_formats().end()) {
    // Libraries read these by path: the same refusals as read_input_file (regular files, size cap) first.
    check_input_file(path, kMaxMeshBytes);
    MeshFile file = format->second(path, options);
    check_registered_mesh(path, file.mesh);
    return file;
  }
  if (status.type() != fs::file_type::not_found && !is_mesh_extension(ext)) fail(path, unknown_format(ext, mesh_extensions()));
  if (!options.mesh_name.empty()) fail(path, "holds one mesh: there is no mesh to choose by name ('" + options.mesh_name + "')");
  return {parse_mesh(read_input_file(path, kMaxMeshBytes), ext, path), {}};
}

Mesh parse_mesh(const std::string& bytes, const std::string& extension, const std::string& path) {
  std::string ext = extension;
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (!is_mesh_extension(ext)) fail(path, unknown_format(ext, {".obj", ".off", ".ply", ".stl"}));
  Origins origins;
  Mesh mesh;
  if (ext == ".obj")
    mesh = read_obj(path, bytes, origins);
  else if (ext == ".off")
    mesh = read_ascii_off(path, bytes, origins);
  else if (ext == ".ply")
    mesh = read_ply(path, bytes, origins);
  else
    mesh = read_stl(path, bytes, origins);
  check_read_mesh(path, mesh, origins);
  return mesh;
}

void write_mesh(const std::string& path, const Mesh& mesh) {
  const std::string ext = lower_extension(path);
  if (!is_mesh_extension(ext)) fail(path, unknown_format(ext, {".obj", ".off", ".ply", ".stl"}));
  check_writable(path, mesh);
  write_atomically(path, ext == ".obj" ? obj_text(mesh) : openmesh_bytes(path, mesh, ext));
}

}  // namespace handrig
