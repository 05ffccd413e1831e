// Mesh files. PLY and STL are read by OpenMesh; OFF, PLY and STL are written by it.
// OBJ is parsed and written here, because OpenMesh 9's OBJ reader parses coordinates as float
// (positions would not round-trip), keeps texture coordinates only as float values per halfedge
// (their indices are lost) and normals only per vertex (the last corner wins), and its writer
// cannot write per-corner data. ASCII OFF is parsed here too (see read_ascii_off).
// Every mesh read, whatever its format, is then rebuilt in OpenMesh's halfedge structure, which
// rejects non-manifold and inconsistently oriented triangles, so no renumbered mesh gets through.
#include "mesh/mesh_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include "dffd/error.h"

namespace handrig {
namespace {

namespace fs = std::filesystem;

struct OmTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using OmMesh = OpenMesh::PolyMesh_ArrayKernelT<OmTraits>;

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw InputError(path + ": " + what); }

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

// ---- Reading: shared pieces ---------------------------------------------------------------------

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) fail(path, std::string("cannot be opened: ") + std::strerror(errno));
  const std::streamoff size = in.tellg();
  if (size < 0) fail(path, "cannot be read: not a regular file");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) fail(path, "cannot be read");
  return bytes;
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
void fan_triangulate(const std::vector<int>& corners, std::vector<std::array<int, 3>>& out) {
  for (std::size_t k = 1; k + 1 < corners.size(); ++k) out.push_back({corners[0], corners[k], corners[k + 1]});
}

/// Appends one polygon's fan to `mesh.triangles` and records where it came from.
void add_polygon(const std::vector<int>& corners, int line, Mesh& mesh, Origins& origins) {
  const int face = static_cast<int>(origins.line_of_face.size());
  origins.line_of_face.push_back(line);
  fan_triangulate(corners, mesh.triangles);
  origins.face_of_triangle.resize(mesh.triangles.size(), face);
}

/// A text file read line by line, '#' comments removed, with exact (double) numbers and messages
/// that name the file and the line.
class TextLines {
 public:
  TextLines(const std::string& path, const std::string& text) : path_(path), text_(text) {}

  /// Moves to the next line that has tokens; false at the end of the file.
  bool next() {
    while (pos_ <= text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string::npos) end = text_.size();
      std::string_view line = std::string_view(text_).substr(pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      line = line.substr(0, line.find('#'));
      tokens_.clear();
      const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
      for (std::size_t i = 0; i < line.size();) {
        while (i < line.size() && blank(line[i])) ++i;
        std::size_t j = i;
        while (j < line.size() && !blank(line[j])) ++j;
        if (j > i) tokens_.push_back(line.substr(i, j - i));
        i = j;
      }
      if (!tokens_.empty()) return true;
    }
    return false;
  }

  const std::vector<std::string_view>& tokens() const { return tokens_; }
  int line() const { return line_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail_here(const std::string& what) const {
    fail(path_, "line " + std::to_string(line_) + ": " + what);
  }

  double number(std::string_view token) const {
    std::string_view digits = token;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) {
      const bool underflow = digits.find("e-") != std::string_view::npos || digits.find("E-") != std::string_view::npos;
      if (!underflow) fail_here("number '" + std::string(token) + "' is out of range");
      return digits[0] == '-' ? -0.0 : 0.0;
    }
    if (ec != std::errc() || end != digits.data() + digits.size())
      fail_here("'" + std::string(token) + "' is not a number");
    if (!std::isfinite(value)) fail_here("non-finite number '" + std::string(token) + "'");
    return value;
  }

  Vec3 point(std::size_t first) const {
    return {number(tokens_[first]), number(tokens_[first + 1]), number(tokens_[first + 2])};
  }

  /// An integer in the range of int; `what` names it in the message otherwise.
  long long integer(std::string_view token, std::string_view what) const {
    long long value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size() || value > INT32_MAX || value < INT32_MIN)
      fail_here("bad " + std::string(what) + " '" + std::string(token) + "'");
    return value;
  }

  /// Fails when `corners` (0-based, as stored) repeats a vertex; `shown` is added for messages.
  void check_distinct(const std::vector<int>& corners, int shown) const {
    for (std::size_t i = 0; i < corners.size(); ++i)
      for (std::size_t j = i + 1; j < corners.size(); ++j)
        if (corners[i] == corners[j])
          fail_here("the face uses vertex " + std::to_string(corners[i] + shown) + " twice");
  }

 private:
  const std::string& path_;
  const std::string& text_;
  std::size_t pos_ = 0;
  int line_ = 0;
  std::vector<std::string_view> tokens_;
};

// ---- Reading OBJ --------------------------------------------------------------------------------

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

// ---- Reading ASCII OFF --------------------------------------------------------------------------

/// ASCII OFF, one vertex or face per line (extra numbers such as colours are ignored), '#'
/// comments anywhere, counts on the header line or the next one. Parsed here because OpenMesh 9's
/// OFF reader reads floats, rejects comments and counts on the header line, and reports success
/// on truncated files; its binary OFF reader misreads standard (big-endian) files, so binary OFF
/// is refused.
Mesh read_ascii_off(const std::string& path, const std::string& text, Origins& origins) {
  TextLines in(path, text);
  if (!in.next() || !in.tokens()[0].ends_with("OFF")) fail(path, "is not an OFF file: it must start with OFF");
  const std::string_view keyword = in.tokens()[0];
  if (in.tokens().size() > 1 && in.tokens()[1] == "BINARY")
    fail(path, "binary OFF is not supported: save the mesh as ASCII OFF, OBJ or PLY");
  if (keyword.find('4') != std::string_view::npos || keyword.find('n') != std::string_view::npos)
    in.fail_here("4D and n-dimensional OFF files are not supported");
  std::vector<std::string_view> counts(in.tokens().begin() + 1, in.tokens().end());
  if (counts.empty() && in.next()) counts = in.tokens();
  if (counts.size() < 2) fail(path, "the OFF header needs the vertex and face counts");
  const long long vertices = in.integer(counts[0], "vertex count"), faces = in.integer(counts[1], "face count");
  if (vertices < 0 || faces < 0) in.fail_here("negative vertex or face count");

  Mesh mesh;
  mesh.positions.reserve(std::min<std::size_t>(vertices, text.size() / 6));
  for (long long i = 0; i < vertices; ++i) {
    if (!in.next())
      fail(path, "ends after " + std::to_string(i) + " of the " + std::to_string(vertices) + " vertices it declares");
    if (in.tokens().size() < 3) in.fail_here("a vertex needs 3 coordinates");
    mesh.positions.push_back(in.point(0));
  }
  std::vector<int> corners;
  for (long long f = 0; f < faces; ++f) {
    if (!in.next())
      fail(path, "ends after " + std::to_string(f) + " of the " + std::to_string(faces) + " faces it declares");
    const auto& t = in.tokens();
    const long long n = in.integer(t[0], "corner count");
    if (n < 3) in.fail_here("a face needs at least 3 corners");
    if (static_cast<long long>(t.size()) < n + 1)
      in.fail_here("the face lists fewer than " + std::to_string(n) + " vertices");
    corners.clear();
    for (long long k = 1; k <= n; ++k) {
      const long long v = in.integer(t[k], "vertex index");
      if (v < 0 || v >= vertices)
        in.fail_here("vertex " + std::to_string(v) + " does not exist (there are " + std::to_string(vertices) + ")");
      corners.push_back(static_cast<int>(v));
    }
    in.check_distinct(corners, 0);
    add_polygon(corners, in.line(), mesh, origins);
  }
  return mesh;
}

// ---- Reading PLY and STL through OpenMesh -------------------------------------------------------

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

// ---- Checks shared by all formats ---------------------------------------------------------------

void check_finite(const std::string& path, const Mesh& mesh, const std::string& consequence) {
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    if (!is_finite(mesh.positions[i]))
      fail(path, "vertex " + std::to_string(i) + " (counting from 0) has a non-finite coordinate" + consequence);
  for (const auto& uv : mesh.uvs)
    if (!std::isfinite(uv[0]) || !std::isfinite(uv[1])) fail(path, "a texture coordinate is not finite" + consequence);
  for (const auto& n : mesh.normals)
    if (!is_finite(n)) fail(path, "a normal is not finite" + consequence);
}

/// The triangles in OpenMesh's halfedge structure; returns the first triangle it cannot add
/// (degenerate, non-manifold edge or vertex, or orientation opposite to a neighbour's), if any.
std::optional<std::size_t> build_openmesh(const Mesh& mesh, OmMesh& om) {
  om.reserve(mesh.positions.size(), mesh.triangles.size() * 3 / 2 + 3, mesh.triangles.size());
  std::vector<OmMesh::VertexHandle> vertices;
  vertices.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions) vertices.push_back(om.add_vertex({p.x, p.y, p.z}));
  OpenMeshSession session;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) return t;
    if (!om.add_face(vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]).is_valid()) return t;
  }
  return std::nullopt;
}

void check_read_mesh(const std::string& path, const Mesh& mesh, const Origins& origins) {
  if (mesh.positions.empty()) fail(path, "has no vertices");
  if (mesh.triangles.empty()) fail(path, "has no faces");
  check_finite(path, mesh, "");
  OmMesh om;
  if (const auto bad = build_openmesh(mesh, om))
    fail(path, "non-manifold: " + origins.describe(*bad) +
                   " shares an edge with two other faces, or meets a neighbour with the opposite orientation, "
                   "or closes a second fan around a vertex");
}

// ---- Writing ------------------------------------------------------------------------------------

void check_writable(const std::string& path, const Mesh& mesh) {
  const std::string nothing = "; nothing was written";
  const auto check_indices = [&](const std::vector<std::array<int, 3>>& triangles, std::size_t count,
                                 const char* what) {
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (int i : triangles[t])
        if (i < 0 || static_cast<std::size_t>(i) >= count)
          fail(path, "triangle " + std::to_string(t) + " refers to " + what + " " + std::to_string(i) + " of " +
                         std::to_string(count) + nothing);
  };
  check_indices(mesh.triangles, mesh.positions.size(), "vertex");
  check_indices(mesh.uv_triangles, mesh.uvs.size(), "texture coordinate");
  check_indices(mesh.normal_triangles, mesh.normals.size(), "normal");
  if (!mesh.uv_triangles.empty() && mesh.uv_triangles.size() != mesh.triangles.size())
    fail(path, "the mesh has texture coordinates for " + std::to_string(mesh.uv_triangles.size()) + " of " +
                   std::to_string(mesh.triangles.size()) + " triangles" + nothing);
  if (!mesh.normal_triangles.empty() && mesh.normal_triangles.size() != mesh.triangles.size())
    fail(path, "the mesh has normals for " + std::to_string(mesh.normal_triangles.size()) + " of " +
                   std::to_string(mesh.triangles.size()) + " triangles" + nothing);
  check_finite(path, mesh, nothing);
}

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.push_back(' ');
  out.append(buffer, result.ptr);
}

/// OBJ text: shortest decimal form that reads back as the same double, independent of locale.
std::string obj_text(const Mesh& mesh) {
  const bool with_uvs = !mesh.uv_triangles.empty(), with_normals = !mesh.normal_triangles.empty();
  std::string out = "# handrig mesh: " + std::to_string(mesh.positions.size()) + " vertices, " +
                    std::to_string(mesh.triangles.size()) + " triangles\n";
  for (const Vec3& p : mesh.positions) {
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
    for (const Vec3& n : mesh.normals) {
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

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

/// Writes `bytes` to a new temporary file beside `path`, flushes it, renames it over `path` and
/// flushes the folder. Throws InputError naming `path`; the temporary file is removed on failure.
void write_atomically(const std::string& path, const std::string& bytes) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const auto error = [&](const std::string& what) {
    fail(path, "cannot be written: " + what + "; the file is unchanged");
  };

  std::string temporary;
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    std::string name(1, '.');
    name += target.filename().string();
    name += ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    temporary = (folder / name).string();
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && (errno != EEXIST || attempt > 100)) error(std::strerror(errno));
  }
  FileDescriptor file(fd);
  const auto give_up = [&](const std::string& what) {
    ::close(file.release());
    ::unlink(temporary.c_str());
    error(what);
  };
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(file.get(), bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) give_up(std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(file.get()) != 0) give_up(std::strerror(errno));
  if (::close(file.release()) != 0) {
    ::unlink(temporary.c_str());
    error(std::strerror(errno));
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temporary.c_str());
    error(reason);
  }
  FileDescriptor dir(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dir.get() >= 0) ::fsync(dir.get());
}

}  // namespace

Mesh read_mesh(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) fail(path, "no such file");
  if (ec) fail(path, "cannot be accessed: " + ec.message());
  if (fs::is_directory(status)) fail(path, "is a folder, not a mesh file");
  const std::string ext = lower_extension(path);
  if (!is_mesh_extension(ext)) fail(path, unknown_format(ext));

  Origins origins;
  const std::string bytes = read_bytes(path);
  Mesh mesh;
  if (ext == ".obj")
    mesh = ObjParser(path, bytes).parse(origins);
  else if (ext == ".off")
    mesh = read_ascii_off(path, bytes, origins);
  else
    mesh = read_with_openmesh(path, ext, bytes, origins);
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
