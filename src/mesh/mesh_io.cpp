// Mesh files: the format is chosen by the extension. OBJ is read and written in obj_format.cpp,
// ASCII OFF is read in off_format.cpp, PLY in ply_format.cpp, STL in stl_format.cpp; OFF, PLY and
// STL are written by OpenMesh in openmesh_format.cpp.
// Every mesh read, whatever its format, is then rebuilt in OpenMesh's halfedge structure, which
// rejects non-manifold and inconsistently oriented triangles, so no renumbered mesh gets through.
#include "mesh/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <system_error>

#include "mesh/atomic_file.h"
#include "mesh/mesh_io_detail.h"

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

std::string unknown_format(const std::string& ext) {
  const std::string use = "use .obj, .off, .ply or .stl";
  return ext.empty() ? "has no extension to tell its format: " + use : "unknown mesh format '" + ext + "': " + use;
}

}  // namespace

Mesh read_mesh(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) fail(path, "is a folder, not a mesh file");
  const std::string ext = lower_extension(path);
  if (status.type() != fs::file_type::not_found && !is_mesh_extension(ext)) fail(path, unknown_format(ext));
  return parse_mesh(read_input_file(path, kMaxMeshBytes), ext, path);
}

Mesh parse_mesh(const std::string& bytes, const std::string& extension, const std::string& path) {
  std::string ext = extension;
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (!is_mesh_extension(ext)) fail(path, unknown_format(ext));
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
  if (!is_mesh_extension(ext)) fail(path, unknown_format(ext));
  check_writable(path, mesh);
  write_atomically(path, ext == ".obj" ? obj_text(mesh) : openmesh_bytes(path, mesh, ext));
}

}  // namespace handrig
