// OBJ is parsed and written here, because OpenMesh 9's OBJ reader parses coordinates as float
// (positions would not round-trip), keeps texture coordinates only as float values per halfedge
// (their indices are lost) and normals only per vertex (the last corner wins), and its writer
// cannot write per-corner data.
#include <charconv>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mesh/mesh_io_detail.h"
#include "mesh/text_lines.h"

namespace handrig::mesh_io_detail {
namespace {

/// OBJ: `v`, `vt`, `vn` and `f` (corners `v`, `v/vt`, `v//vn`, `v/vt/vn`, 1-based or negative
/// relative indices); everything else (groups, materials, smoothing, lines) is ignored.
class ObjParser {
 public:
  ObjParser(const std::string& path, const std::string& text) : in_(path, text) {}

  Mesh parse(Origins& origins) {
    while (in_.next()) {
      const auto& t = in_.tokens();
      if (t[0] == "v") {
        if (t.size() < 4) in_.fail_here("a vertex needs 3 coordinates");
        mesh_.positions.push_back(in_.point(1));
      } else if (t[0] == "vt") {
        if (t.size() < 2) in_.fail_here("a texture coordinate needs at least 1 number");
        mesh_.uvs.push_back({in_.number(t[1]), t.size() > 2 ? in_.number(t[2]) : 0.0});
      } else if (t[0] == "vn") {
        if (t.size() < 4) in_.fail_here("a normal needs 3 coordinates");
        mesh_.normals.push_back(in_.point(1));
      } else if (t[0] == "f") {
        parse_face();
      }
    }
    finish(origins);
    return std::move(mesh_);
  }

 private:
  static constexpr int kAbsent = -1;

  /// One `f` line: its corners are v_[first, first + count), likewise vt_ and vn_ (kAbsent when
  /// the face has none). Indices are 0-based, their range is checked in finish().
  struct Face {
    int line, first, count;
    bool with_vt, with_vn;
  };

  /// A 1-based or negative (relative to the `defined_so_far` entries before it) OBJ index, 0-based.
  /// `what` is "vertex index", "normal index" etc.
  int index(std::string_view token, std::size_t defined_so_far, std::string_view what) const {
    const long long value = in_.integer(token, what);
    if (value == 0) in_.fail_here("bad " + std::string(what) + " 0 (OBJ indices start at 1)");
    if (value > 0) return static_cast<int>(value - 1);
    const long long resolved = static_cast<long long>(defined_so_far) + value;
    if (resolved < 0) in_.fail_here(std::string(what) + " " + std::to_string(value) + " points before the first one");
    return static_cast<int>(resolved);
  }

  void parse_face() {
    const auto& t = in_.tokens();
    if (t.size() < 4) in_.fail_here("a face needs at least 3 corners");
    Face face{in_.line(), static_cast<int>(v_.size()), static_cast<int>(t.size() - 1), false, false};
    int with_vt = 0, with_vn = 0;
    for (std::size_t c = 1; c < t.size(); ++c) {
      std::string_view corner = t[c], parts[3];
      int n = 0;
      for (std::size_t slash; n < 2 && (slash = corner.find('/')) != std::string_view::npos; ++n) {
        parts[n] = corner.substr(0, slash);
        corner.remove_prefix(slash + 1);
      }
      parts[n] = corner;
      if (parts[0].empty()) in_.fail_here("face corner '" + std::string(t[c]) + "' has no vertex index");
      v_.push_back(index(parts[0], mesh_.positions.size(), "vertex index"));
      vt_.push_back(parts[1].empty() ? kAbsent : index(parts[1], mesh_.uvs.size(), "texture coordinate index"));
      vn_.push_back(parts[2].empty() ? kAbsent : index(parts[2], mesh_.normals.size(), "normal index"));
      with_vt += vt_.back() != kAbsent;
      with_vn += vn_.back() != kAbsent;
    }
    if ((with_vt != 0 && with_vt != face.count) || (with_vn != 0 && with_vn != face.count))
      in_.fail_here("some corners of this face have texture coordinates or normals and others do not");
    face.with_vt = with_vt != 0;
    face.with_vn = with_vn != 0;
    corners_.assign(v_.end() - face.count, v_.end());
    in_.check_distinct(corners_, 1);
    faces_.push_back(face);
  }

  /// The face's corners taken from `all`, after checking they index one of `count` entries.
  const std::vector<int>& corners(const Face& f, const std::vector<int>& all, std::size_t count, const char* what) {
    corners_.assign(all.begin() + f.first, all.begin() + f.first + f.count);
    for (int i : corners_)
      if (static_cast<std::size_t>(i) >= count)
        fail(in_.path(), "line " + std::to_string(f.line) + ": " + what + " " + std::to_string(i + 1) +
                             " does not exist (there are " + std::to_string(count) + ")");
    return corners_;
  }

  void finish(Origins& origins) {
    if (mesh_.positions.empty()) fail(in_.path(), "has no vertices");
    if (faces_.empty()) fail(in_.path(), "has no faces");
    const bool with_uvs = faces_[0].with_vt, with_normals = faces_[0].with_vn;
    for (const Face& f : faces_) {
      if (f.with_vt != with_uvs || f.with_vn != with_normals)
        fail(in_.path(), "line " + std::to_string(f.line) +
                             ": texture coordinates and normals must be given on every face or on none (line " +
                             std::to_string(faces_[0].line) + " differs)");
      add_polygon(corners(f, v_, mesh_.positions.size(), "vertex"), f.line, mesh_, origins);
      if (with_uvs) fan_triangulate(corners(f, vt_, mesh_.uvs.size(), "texture coordinate"), mesh_.uv_triangles);
      if (with_normals) fan_triangulate(corners(f, vn_, mesh_.normals.size(), "normal"), mesh_.normal_triangles);
    }
    if (!with_uvs) mesh_.uvs.clear();
    if (!with_normals) mesh_.normals.clear();
  }

  TextLines in_;
  Mesh mesh_;
  std::vector<Face> faces_;
  std::vector<int> v_, vt_, vn_, corners_;
};

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.push_back(' ');
  out.append(buffer, result.ptr);
}

}  // namespace

Mesh read_obj(const std::string& path, const std::string& text, Origins& origins) {
  return ObjParser(path, text).parse(origins);
}

std::string obj_text(const Mesh& mesh) {
  const bool with_uvs = !mesh.uv_triangles.empty(), with_normals = !mesh.normal_triangles.empty();
  std::string out = "# handrig mesh: " + std::to_string(mesh.positions.size()) + " vertices, " +
                    std::to_string(mesh.triangles.size()) + " triangles\n";
  for (const glm::dvec3& p : mesh.positions) {
    out += 'v';
    for (int i = 0; i < 3; ++i) append_number(out, p[i]);
    out += '\n';
  }
  if (with_uvs)
    for (const auto& uv : mesh.uvs) {
      out += "vt";
      append_number(out, uv[0]);
      append_number(out, uv[1]);
      out += '\n';
    }
  if (with_normals)
    for (const glm::dvec3& n : mesh.normals) {
      out += "vn";
      for (int i = 0; i < 3; ++i) append_number(out, n[i]);
      out += '\n';
    }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    out += 'f';
    for (int k = 0; k < 3; ++k) {
      out += ' ' + std::to_string(mesh.triangles[t][k] + 1);
      if (with_uvs || with_normals) out += '/';
      if (with_uvs) out += std::to_string(mesh.uv_triangles[t][k] + 1);
      if (with_normals) out += '/' + std::to_string(mesh.normal_triangles[t][k] + 1);
    }
    out += '\n';
  }
  return out;
}

}  // namespace handrig::mesh_io_detail
