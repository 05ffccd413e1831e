// PLY is read here, not by OpenMesh 9, whose reader crashes on a property before any element,
// never returns on a header without end_header or on an element count of 2^63, ends in bad_alloc
// on counts it cannot hold, and writes to the terminal. The header is checked line by line, every
// count against the bytes that follow it, and every number before it is used.
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "mesh/mesh_io_detail.h"
#include "mesh/text_lines.h"

namespace handrig::mesh_io_detail {
namespace {

enum class Encoding { ascii, little_endian, big_endian };

/// A scalar type of the PLY header and its size in bytes (0: not a type).
struct ScalarType {
  char kind = 0;  ///< 'i' signed, 'u' unsigned, 'f' floating point
  int size = 0;
};

ScalarType scalar_type(std::string_view name) {
  if (name == "char" || name == "int8") return {'i', 1};
  if (name == "uchar" || name == "uint8") return {'u', 1};
  if (name == "short" || name == "int16") return {'i', 2};
  if (name == "ushort" || name == "uint16") return {'u', 2};
  if (name == "int" || name == "int32") return {'i', 4};
  if (name == "uint" || name == "uint32") return {'u', 4};
  if (name == "float" || name == "float32") return {'f', 4};
  if (name == "double" || name == "float64") return {'f', 8};
  return {};
}

struct Property {
  std::string name;
  ScalarType type;        ///< the value's type (a list's entries)
  ScalarType count_type;  ///< a list's count (size 0: not a list)
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  int line = 0;
  std::vector<Property> properties;
};

/// Largest count of rows handrig reads from one element (vertex indices are ints).
constexpr std::uint64_t kMaxRows = static_cast<std::uint64_t>(std::numeric_limits<int>::max());

struct Header {
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
  std::size_t body = 0;  ///< offset of the first byte after end_header's line
  int lines = 0;         ///< lines in the header
};

Header read_header(const std::string& path, const std::string& bytes) {
  Header h;
  std::size_t pos = 0;
  bool format_seen = false;
  std::unordered_set<std::string> names;
  for (int line = 1;; ++line) {
    if (pos >= bytes.size()) fail(path, "the PLY header has no end_header line: the file is truncated or not PLY");
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    std::string_view text = std::string_view(bytes).substr(pos, end - pos);
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    pos = end + 1;
    h.lines = line;
    std::vector<std::string_view> words;
    for (std::size_t i = 0; i < text.size();) {
      while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
      std::size_t j = i;
      while (j < text.size() && text[j] != ' ' && text[j] != '\t') ++j;
      if (j > i) words.push_back(text.substr(i, j - i));
      i = j;
    }
    const std::string at = "line " + std::to_string(line) + ": ";
    if (line == 1) {
      if (words.size() != 1 || words[0] != "ply") fail(path, "is not a PLY file: it must start with the line \"ply\"");
      continue;
    }
    if (words.empty()) continue;
    const std::string_view key = words[0];
    if (key == "comment" || key == "obj_info") continue;
    if (key == "end_header") {
      if (!format_seen) fail(path, at + "the PLY header has no format line");
      h.body = std::min(pos, bytes.size());
      return h;
    }
    if (key == "format") {
      if (words.size() != 3 || words[2] != "1.0") fail(path, at + "expected \"format ascii|binary_little_endian|binary_big_endian 1.0\"");
      if (words[1] == "ascii")
        h.encoding = Encoding::ascii;
      else if (words[1] == "binary_little_endian")
        h.encoding = Encoding::little_endian;
      else if (words[1] == "binary_big_endian")
        h.encoding = Encoding::big_endian;
      else
        fail(path, at + "unknown PLY format '" + std::string(words[1]) + "'");
      format_seen = true;
    } else if (key == "element") {
      if (words.size() != 3) fail(path, at + "expected \"element NAME COUNT\"");
      Element e;
      e.name = words[1];
      e.line = line;
      const auto [p, ec] = std::from_chars(words[2].data(), words[2].data() + words[2].size(), e.count);
      if (ec == std::errc::result_out_of_range || (ec == std::errc() && e.count > kMaxRows))
        fail(path, at + "element " + e.name + " declares " + std::string(words[2]) + " rows, more than handrig reads (" +
                       std::to_string(kMaxRows) + ")");
      if (ec != std::errc() || p != words[2].data() + words[2].size())
        fail(path, at + "bad element count '" + std::string(words[2]) + "'");
      if (!names.insert(e.name).second) fail(path, at + "a second element " + e.name);
      h.elements.push_back(e);
    } else if (key == "property") {
      if (h.elements.empty()) fail(path, at + "a property before any element");
      Property p;
      if (words.size() == 5 && words[1] == "list") {
        p.count_type = scalar_type(words[2]);
        p.type = scalar_type(words[3]);
        p.name = words[4];
        if (p.count_type.size == 0 || p.count_type.kind == 'f')
          fail(path, at + "a list's count must have an integer type, got '" + std::string(words[2]) + "'");
      } else if (words.size() == 3) {
        p.type = scalar_type(words[1]);
        p.name = words[2];
      } else {
        fail(path, at + "expected \"property TYPE NAME\" or \"property list COUNT_TYPE TYPE NAME\"");
      }
      if (p.type.size == 0) fail(path, at + "unknown property type in '" + std::string(text) + "'");
      h.elements.back().properties.push_back(p);
    } else {
      fail(path, at + "unknown PLY header line '" + std::string(text) + "'");
    }
  }
}

/// Which row a value belongs to, for messages ("vertex 3"): built only when one is needed.
struct Row {
  const std::string& element;
  std::uint64_t index;
  std::string text() const { return element + " " + std::to_string(index); }
};

/// Reads the rows of the body, one value at a time, in either encoding.
class Body {
 public:
  Body(const std::string& path, const std::string& bytes, const Header& header)
      : path_(path), bytes_(bytes), encoding_(header.encoding), pos_(header.body), line_(header.lines + 1) {}

  /// The next value, of type `type`; `what` names it in messages ("vertex 3", "face 7").
  double value(ScalarType type, const Row& what) {
    if (encoding_ == Encoding::ascii) return ascii_value(type, what);
    return binary_value(type, what);
  }

  /// "line L (vertex 3)" in ASCII, "vertex 3" in binary.
  std::string where(const Row& what) const {
    return encoding_ == Encoding::ascii ? "line " + std::to_string(line_) + " (" + what.text() + ")" : what.text();
  }
  [[noreturn]] void fail_at(const Row& what, const std::string& problem) const {
    fail(path_, where(what) + ": " + problem);
  }

 private:
  double ascii_value(ScalarType type, const Row& what) {
    while (pos_ < bytes_.size() && is_blank(bytes_[pos_])) {
      if (bytes_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= bytes_.size()) fail(path_, "ends in " + what.text() + ": the file is truncated");
    std::size_t end = pos_;
    while (end < bytes_.size() && !is_blank(bytes_[end])) ++end;
    const std::string_view token = std::string_view(bytes_).substr(pos_, end - pos_);
    pos_ = end;
    if (type.kind == 'f')
      return round(type, TextLines::parse_number(token, [&](const std::string& m) { fail_at(what, m); }));
    long long v = 0;
    const auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || p != token.data() + token.size()) fail_at(what, "'" + std::string(token) + "' is not an integer");
    return static_cast<double>(v);
  }

  double binary_value(ScalarType type, const Row& what) {
    if (bytes_.size() - pos_ < static_cast<std::size_t>(type.size)) fail(path_, "ends in " + what.text() + ": the file is truncated");
    std::uint64_t raw = 0;
    for (int i = 0; i < type.size; ++i) {
      const auto byte = static_cast<unsigned char>(bytes_[pos_ + (encoding_ == Encoding::little_endian ? i : type.size - 1 - i)]);
      raw |= static_cast<std::uint64_t>(byte) << (8 * i);
    }
    pos_ += type.size;
    double v = 0;
    if (type.kind == 'f') {
      v = type.size == 4 ? static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(raw))) : std::bit_cast<double>(raw);
      if (const auto problem = magnitude_problem(v)) fail_at(what, "a coordinate is " + *problem);
    } else if (type.kind == 'u') {
      v = static_cast<double>(raw);
    } else {
      const int bits = 8 * type.size;
      const std::int64_t s = bits == 64 ? static_cast<std::int64_t>(raw)
                                        : static_cast<std::int64_t>(raw << (64 - bits)) >> (64 - bits);
      v = static_cast<double>(s);
    }
    return v;
  }

  static double round(ScalarType type, double v) { return type.size == 4 ? static_cast<double>(static_cast<float>(v)) : v; }
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

  const std::string& path_;
  const std::string& bytes_;
  Encoding encoding_;
  std::size_t pos_;
  int line_;
};

/// The fewest bytes a row of `e` takes: binary, its scalars and list counts; ASCII, two per value.
std::uint64_t min_row_bytes(const Element& e, Encoding encoding) {
  std::uint64_t n = 0;
  for (const Property& p : e.properties) n += encoding == Encoding::ascii ? 2 : (p.count_type.size ? p.count_type.size : p.type.size);
  return n;
}

}  // namespace

Mesh read_ply(const std::string& path, const std::string& bytes, Origins& origins) {
  const Header h = read_header(path, bytes);
  const std::uint64_t available = bytes.size() - h.body;
  std::uint64_t needed = 0;
  for (const Element& e : h.elements) needed += e.count * min_row_bytes(e, h.encoding);  // counts < 2^31, rows < 2^40
  if (needed > available)
    fail(path, "the header declares rows that need at least " + std::to_string(needed) + " bytes, but only " +
                   std::to_string(available) + " follow it: the file is truncated or its counts are wrong");

  const Element* vertex = nullptr;
  const Element* face = nullptr;
  for (const Element& e : h.elements) {
    if (e.name == "vertex") vertex = &e;
    if (e.name == "face") face = &e;
  }
  if (!vertex || vertex->count == 0) fail(path, "has no vertices");
  int xyz[3] = {-1, -1, -1};
  for (int k = 0; k < static_cast<int>(vertex->properties.size()); ++k) {
    const Property& p = vertex->properties[k];
    for (int c = 0; c < 3; ++c)
      if (p.name == std::string(1, static_cast<char>('x' + c))) {
        if (p.count_type.size) fail(path, "line " + std::to_string(vertex->line) + ": vertex property " + p.name + " is a list");
        xyz[c] = k;
      }
  }
  if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) fail(path, "line " + std::to_string(vertex->line) + ": the vertices need properties x, y and z");
  if (!face || face->count == 0) fail(path, "has no faces");
  int corners_at = -1;
  for (int k = 0; k < static_cast<int>(face->properties.size()); ++k) {
    const Property& p = face->properties[k];
    if (p.count_type.size && (p.name == "vertex_indices" || p.name == "vertex_index")) corners_at = k;
  }
  if (corners_at < 0) fail(path, "line " + std::to_string(face->line) + ": the faces need a list property vertex_indices");
  if (face->properties[corners_at].type.kind == 'f') fail(path, "line " + std::to_string(face->line) + ": vertex indices must be integers");

  Mesh mesh;
  Body body(path, bytes, h);
  std::vector<int> corners;
  for (const Element& e : h.elements) {
    const bool is_vertex = &e == vertex, is_face = &e == face;
    if (e.properties.empty()) continue;  // rows of nothing take no bytes
    if (is_vertex) mesh.positions.reserve(e.count);
    for (std::uint64_t row = 0; row < e.count; ++row) {
      const Row what{e.name, row};
      double p[3] = {0, 0, 0};
      corners.clear();
      for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
        const Property& prop = e.properties[k];
        if (!prop.count_type.size) {
          const double v = body.value(prop.type, what);
          for (int c = 0; c < 3; ++c)
            if (is_vertex && k == xyz[c]) p[c] = v;
          continue;
        }
        const double n = body.value(prop.count_type, what);
        if (n < 0) body.fail_at(what, "a list has a negative length");
        const bool is_corners = is_face && k == corners_at;
        if (is_corners && n < 3) body.fail_at(what, "a face needs at least 3 corners, got " + std::to_string(static_cast<long long>(n)));
        for (double i = 0; i < n; ++i) {
          const double v = body.value(prop.type, what);
          if (!is_corners) continue;
          if (!(v >= 0 && v < static_cast<double>(vertex->count)))
            body.fail_at(what, "vertex " + std::to_string(static_cast<long long>(v)) + " does not exist (there are " +
                                   std::to_string(vertex->count) + ")");
          corners.push_back(static_cast<int>(v));
        }
        if (is_corners)
          if (const auto twice = repeated_corner(corners)) body.fail_at(what, "the face uses vertex " + std::to_string(*twice) + " twice");
      }
      if (is_vertex) mesh.positions.push_back({p[0], p[1], p[2]});
      if (is_face) {
        fan_triangulate(corners, mesh.triangles);
        origins.face_of_triangle.resize(mesh.triangles.size(), static_cast<int>(row));
      }
    }
  }
  return mesh;
}

}  // namespace handrig::mesh_io_detail
