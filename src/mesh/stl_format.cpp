// STL is read here, not by OpenMesh 9, whose ASCII reader turns a coordinate beyond float range
// (1e400, -1e308) into zeros without a word and misreads nan, inf and hex floats, and whose
// binary reader believes any triangle count. Coordinates are single precision, as in every STL
// file (ASCII numbers are rounded to float, as OpenMesh did), and keep the rule of
// dffd/number_limits.h.
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh_io_detail.h"
#include "mesh/text_lines.h"

namespace handrig::mesh_io_detail {
namespace {

constexpr std::size_t kBinaryHeader = 84;  // 80 bytes of header, then the uint32 triangle count
constexpr std::size_t kBinaryTriangle = 50;

/// Merges equal corners into one vertex, numbered in order of first appearance.
class Corners {
 public:
  explicit Corners(Mesh& mesh) : mesh_(mesh) {}
  int add(float x, float y, float z) {
    // +0 and -0 are one place.
    const Key key{x == 0 ? 0.0f : x, y == 0 ? 0.0f : y, z == 0 ? 0.0f : z};
    const auto [it, fresh] = index_.emplace(key, static_cast<int>(mesh_.positions.size()));
    if (fresh) mesh_.positions.push_back({x, y, z});
    return it->second;
  }

 private:
  struct Key {
    float x, y, z;
    bool operator<(const Key& o) const { return x != o.x ? x < o.x : y != o.y ? y < o.y : z < o.z; }
  };
  Mesh& mesh_;
  std::map<Key, int> index_;
};

void add_triangle(const int (&v)[3], int facet, Mesh& mesh, Origins& origins, int line) {
  mesh.triangles.push_back({v[0], v[1], v[2]});
  origins.face_of_triangle.push_back(facet);
  if (line > 0) origins.line_of_face.push_back(line);
}

std::uint32_t little_endian_u32(const std::string& bytes, std::size_t at) {
  std::uint32_t n = 0;
  for (int i = 3; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(bytes[at + i]);
  return n;
}

Mesh read_binary(const std::string& path, const std::string& bytes, std::uint32_t count, Origins& origins) {
  Mesh mesh;
  Corners corners(mesh);
  for (std::uint32_t t = 0; t < count; ++t) {
    const std::size_t at = kBinaryHeader + t * kBinaryTriangle + 12;  // after the facet normal
    int v[3];
    for (int c = 0; c < 3; ++c) {
      float xyz[3];
      for (int k = 0; k < 3; ++k) {
        xyz[k] = std::bit_cast<float>(little_endian_u32(bytes, at + 12 * c + 4 * k));
        if (const auto problem = magnitude_problem(xyz[k]))
          fail(path, "triangle " + std::to_string(t) + " (counting from 0): a coordinate is " + *problem);
      }
      v[c] = corners.add(xyz[0], xyz[1], xyz[2]);
    }
    add_triangle(v, static_cast<int>(t), mesh, origins, 0);
  }
  return mesh;
}

/// ASCII STL: `solid`, then per triangle `facet normal N N N`, `outer loop`, three `vertex X Y Z`,
/// `endloop`, `endfacet`, then `endsolid`. Keywords are case-insensitive.
Mesh read_ascii(const std::string& path, const std::string& text, Origins& origins) {
  TextLines in(path, text);
  const auto is = [](std::string_view word, std::string_view keyword) {
    if (word.size() != keyword.size()) return false;
    for (std::size_t i = 0; i < word.size(); ++i)
      if (std::tolower(static_cast<unsigned char>(word[i])) != keyword[i]) return false;
    return true;
  };
  const auto expect = [&](std::string_view keyword, std::size_t words) {
    if (!in.next()) fail(path, "ends inside a facet: expected '" + std::string(keyword) + "'");
    if (!is(in.tokens()[0], keyword) || in.tokens().size() < words)
      in.fail_here("expected '" + std::string(keyword) + "', got '" + std::string(in.tokens()[0]) + "'");
  };
  in.next();  // "solid NAME", checked by the caller
  Mesh mesh;
  Corners corners(mesh);
  for (int facet = 0;; ++facet) {
    if (!in.next()) fail(path, "ends without 'endsolid': the file is truncated");
    if (is(in.tokens()[0], "endsolid")) break;
    if (!is(in.tokens()[0], "facet")) in.fail_here("expected 'facet' or 'endsolid', got '" + std::string(in.tokens()[0]) + "'");
    const int line = in.line();
    const auto& t = in.tokens();
    if (t.size() != 5 || !is(t[1], "normal")) in.fail_here("expected 'facet normal NX NY NZ'");
    in.point(2);  // the normal is not used, but must be a number
    expect("outer", 2);
    int v[3];
    for (int c = 0; c < 3; ++c) {
      expect("vertex", 4);
      if (in.tokens().size() != 4) in.fail_here("expected 'vertex X Y Z'");
      const glm::dvec3 p = in.point(1);
      v[c] = corners.add(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
    }
    expect("endloop", 1);
    expect("endfacet", 1);
    add_triangle(v, facet, mesh, origins, line);
  }
  return mesh;
}

}  // namespace

Mesh read_stl(const std::string& path, const std::string& bytes, Origins& origins) {
  if (bytes.size() >= kBinaryHeader) {
    const std::uint32_t count = little_endian_u32(bytes, 80);
    if (bytes.size() == kBinaryHeader + kBinaryTriangle * static_cast<std::uint64_t>(count)) {
      if (count == 0) fail(path, "has no vertices: the binary STL holds no triangles");
      return read_binary(path, bytes, count, origins);
    }
  }
  std::size_t start = 0;
  while (start < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[start]))) ++start;
  if (bytes.compare(start, 5, "solid") == 0) {
    Mesh mesh = read_ascii(path, bytes, origins);
    if (mesh.positions.empty()) fail(path, "has no vertices: the ASCII STL holds no facets");
    return mesh;
  }
  if (bytes.size() >= kBinaryHeader) {
    const std::uint32_t count = little_endian_u32(bytes, 80);
    fail(path, "binary STL declares " + std::to_string(count) + " triangles, which take " +
                   std::to_string(kBinaryHeader + kBinaryTriangle * static_cast<std::uint64_t>(count)) +
                   " bytes, but the file has " + std::to_string(bytes.size()) + ": it is truncated or not STL");
  }
  fail(path, "is not an STL file: an ASCII STL starts with 'solid', a binary one has an 84-byte header");
}

}  // namespace handrig::mesh_io_detail
