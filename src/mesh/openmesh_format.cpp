// PLY and STL are read by OpenMesh; OFF, PLY and STL are written by it. Every mesh read, whatever
// its format, is also rebuilt here in OpenMesh's halfedge structure (check_manifold), which
// rejects non-manifold and inconsistently oriented triangles, so no renumbered mesh gets through.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/mesh_io_detail.h"

namespace handrig::mesh_io_detail {
namespace {

struct OmTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using OmMesh = OpenMesh::PolyMesh_ArrayKernelT<OmTraits>;

/// Serialises calls into OpenMesh's I/O (its reader and writer registry is a global singleton)
/// and mutes its console streams, so the user reads only our message.
class OpenMeshSession {
 public:
  OpenMeshSession()
      : lock_(mutex()), err_(omerr().is_enabled()), log_(omlog().is_enabled()), out_(omout().is_enabled()) {
    omerr().disable();
    omlog().disable();
    omout().disable();
  }
  ~OpenMeshSession() {
    if (err_) omerr().enable();
    if (log_) omlog().enable();
    if (out_) omout().enable();
  }
  OpenMeshSession(const OpenMeshSession&) = delete;
  OpenMeshSession& operator=(const OpenMeshSession&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  bool err_, log_, out_;
};

/// What the file says it holds, to catch vertices OpenMesh duplicated or faces it dropped.
struct Declared {
  std::optional<std::size_t> vertices, faces;
};

Declared declared_ply(const std::string& bytes) {
  std::istringstream in(bytes.substr(0, bytes.find("end_header")));
  Declared d;
  for (std::string line; std::getline(in, line);) {
    std::istringstream w(line);
    std::string keyword, name;
    std::size_t count = 0;
    if (w >> keyword >> name >> count && keyword == "element") {
      if (name == "vertex") d.vertices = count;
      if (name == "face") d.faces = count;
    }
  }
  return d;
}

/// STL declares no vertices (OpenMesh merges equal corners); binary STL has a triangle count,
/// ASCII STL one `facet` per triangle.
Declared declared_stl(const std::string& bytes) {
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    for (int i = 3; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(bytes[80 + i]);
    if (bytes.size() == 84 + 50 * static_cast<std::size_t>(n)) return {std::nullopt, n};
  }
  std::istringstream in(bytes);
  std::size_t facets = 0;
  for (std::string word; in >> word;) facets += word == "facet";
  return {std::nullopt, facets};
}

/// OpenMesh's ASCII PLY reader misreads what is not a finite number (it has been seen to hang on
/// "nan"), so the body of an ASCII PLY is checked token by token first.
void check_ascii_ply_numbers(const std::string& path, const std::string& bytes) {
  const std::size_t header = bytes.find("end_header");
  if (header == std::string::npos) return;
  if (bytes.substr(0, header).find("format ascii") == std::string::npos) return;
  std::size_t line_start = bytes.find('\n', header);
  int line = 1 + static_cast<int>(std::count(bytes.begin(), bytes.begin() + header, '\n'));
  while (line_start != std::string::npos && line_start + 1 < bytes.size()) {
    ++line;
    const std::size_t begin = line_start + 1;
    const std::size_t end = std::min(bytes.find('\n', begin), bytes.size());
    std::istringstream words(bytes.substr(begin, end - begin));
    for (std::string word; words >> word;) {
      double value = 0;
      const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
      if (ec == std::errc::result_out_of_range)
        fail(path, "line " + std::to_string(line) + ": number '" + word + "' is out of range");
      if (ec != std::errc() || ptr != word.data() + word.size() || !std::isfinite(value))
        fail(path, "line " + std::to_string(line) + ": non-finite number '" + word + "'");
    }
    line_start = end < bytes.size() ? end : std::string::npos;
  }
}

/// The triangles in OpenMesh's halfedge structure; returns the first triangle it cannot add
/// (degenerate, non-manifold edge or vertex, or orientation opposite to a neighbour's), if any.
std::optional<std::size_t> build_openmesh(const Mesh& mesh, OmMesh& om) {
  om.reserve(mesh.positions.size(), mesh.triangles.size() * 3 / 2 + 3, mesh.triangles.size());
  std::vector<OmMesh::VertexHandle> vertices;
  vertices.reserve(mesh.positions.size());
  for (const glm::dvec3& p : mesh.positions) vertices.push_back(om.add_vertex({p.x, p.y, p.z}));
  OpenMeshSession session;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) return t;
    if (!om.add_face(vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]).is_valid()) return t;
  }
  return std::nullopt;
}

}  // namespace

Mesh read_with_openmesh(const std::string& path, const std::string& ext, const std::string& bytes, Origins& origins) {
  if (ext == ".ply") check_ascii_ply_numbers(path, bytes);
  const Declared declared = ext == ".ply" ? declared_ply(bytes) : declared_stl(bytes);
  std::string format = ext.substr(1);
  std::transform(format.begin(), format.end(), format.begin(), [](unsigned char c) { return std::toupper(c); });

  OmMesh om;
  om.request_face_status();
  bool ok = false;
  {
    OpenMeshSession session;
    OpenMesh::IO::Options options;
    ok = OpenMesh::IO::read_mesh(om, path, options);
  }
  if (!ok) fail(path, "cannot be read as " + format + ": the file is malformed or truncated");

  for (const auto f : om.faces())
    if (om.status(f).fixed_nonmanifold())
      fail(path, "non-manifold: face " + std::to_string(f.idx()) +
                     " (counting from 0) shares an edge with two other faces, or meets a neighbour with the "
                     "opposite orientation, or closes a second fan around a vertex");
  if (declared.vertices && om.n_vertices() > *declared.vertices)
    fail(path, "non-manifold: the file declares " + std::to_string(*declared.vertices) +
                   " vertices but OpenMesh had to duplicate some, making " + std::to_string(om.n_vertices()));
  if (declared.vertices && om.n_vertices() < *declared.vertices)
    fail(path, "the file declares " + std::to_string(*declared.vertices) + " vertices but only " +
                   std::to_string(om.n_vertices()) + " could be read: it is truncated or malformed");
  if (declared.faces && om.n_faces() != *declared.faces)
    fail(path, "the file declares " + std::to_string(*declared.faces) + " faces but only " +
                   std::to_string(om.n_faces()) +
                   " could be read: a face repeats a vertex or refers to a missing one, or a number is malformed "
                   "or beyond float range");

  Mesh mesh;
  mesh.positions.reserve(om.n_vertices());
  for (const auto v : om.vertices()) {
    const auto& p = om.point(v);
    mesh.positions.push_back({p[0], p[1], p[2]});
  }
  std::vector<int> corners;
  for (const auto f : om.faces()) {
    corners.clear();
    for (const auto v : om.fv_range(f)) corners.push_back(v.idx());
    fan_triangulate(corners, mesh.triangles);
    origins.face_of_triangle.resize(mesh.triangles.size(), f.idx());
  }
  return mesh;
}

void check_manifold(const std::string& path, const Mesh& mesh, const Origins& origins) {
  OmMesh om;
  if (const auto bad = build_openmesh(mesh, om))
    fail(path, "non-manifold: " + origins.describe(*bad) +
                   " shares an edge with two other faces, or meets a neighbour with the opposite orientation, "
                   "or closes a second fan around a vertex");
}

std::string openmesh_bytes(const std::string& path, const Mesh& mesh, const std::string& ext) {
  OmMesh om;
  if (const auto bad = build_openmesh(mesh, om))
    fail(path, "cannot be written as " + ext + ": triangle " + std::to_string(*bad) +
                   " is degenerate, non-manifold or inconsistently oriented, which OpenMesh cannot store; write .obj "
                   "instead");
  std::ostringstream out(std::ios::binary);
  const OpenMesh::IO::Options options = ext == ".stl" ? OpenMesh::IO::Options::Binary : OpenMesh::IO::Options::Default;
  bool ok = false;
  {
    OpenMeshSession session;
    ok = OpenMesh::IO::write_mesh(om, out, ext.substr(1), options, 17);
  }
  if (!ok) fail(path, "OpenMesh could not write the mesh as " + ext + "; nothing was written");
  return out.str();
}

}  // namespace handrig::mesh_io_detail
