// OFF, PLY and STL are written by OpenMesh (it reads nothing: see ply_format.cpp and
// stl_format.cpp for why). Every mesh read, whatever
// its format, is also rebuilt here in OpenMesh's halfedge structure (check_manifold), which
// rejects non-manifold and inconsistently oriented triangles, so no renumbered mesh gets through.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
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
