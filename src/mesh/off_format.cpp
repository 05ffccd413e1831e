#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh_io_detail.h"
#include "mesh/text_lines.h"

namespace handrig::mesh_io_detail {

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

}  // namespace handrig::mesh_io_detail
