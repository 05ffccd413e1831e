// Reading and writing meshes: round trips in every format, vertex order, OBJ extras, atomic writes.
#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "dffd/error.h"
#include "mesh/mesh_io.h"
#include "mesh/primitives.h"

namespace handrig {
namespace {

namespace fs = std::filesystem;

const std::string kFixtures = std::string(HANDRIG_SOURCE_DIR) + "/tests/data/meshes/";

class MeshIo : public testing::TempDirTest {
 protected:
  std::set<std::string> files() const {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.insert(e.path().filename().string());
    return names;
  }

};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A mesh whose coordinates need all 17 digits, so a lossy writer shows.
Mesh awkward_capsule() {
  Mesh m = make_capsule(0.1, 1.0 / 3.0, 3, 4, 7);
  for (glm::dvec3& p : m.positions) p = p * (1 + 1e-9) + glm::dvec3{1e-7 / 3, -2.0 / 7, 1e5 / 3};
  return m;
}

/// Triangles as sets of rotated position triples, for formats that renumber vertices (STL).
std::multiset<std::array<std::array<float, 3>, 3>> geometric_triangles(const Mesh& m) {
  std::multiset<std::array<std::array<float, 3>, 3>> out;
  for (const auto& t : m.triangles) {
    std::array<std::array<float, 3>, 3> corners;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3& p = m.positions[t[k]];
      corners[k] = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
    }
    std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
    out.insert(corners);
  }
  return out;
}

TEST_F(MeshIo, ObjRoundTripIsExact) {
  const Mesh m = awkward_capsule();
  write_mesh(path("m.obj"), m);
  const Mesh r = read_mesh(path("m.obj"));
  EXPECT_EQ(r.positions, m.positions);
  EXPECT_EQ(r.triangles, m.triangles);
  EXPECT_TRUE(r.uvs.empty() && r.uv_triangles.empty() && r.normals.empty() && r.normal_triangles.empty());
}

TEST_F(MeshIo, OffAndPlyRoundTripsKeepOrderAndFacesAtFloatPrecision) {
  // OpenMesh writes OFF and PLY coordinates as float (and reads PLY as float).
  const Mesh m = awkward_capsule();
  for (const std::string name : {"m.off", "m.ply", "M.OFF"}) {
    SCOPED_TRACE(name);
    write_mesh(path(name), m);
    const Mesh r = read_mesh(path(name));
    EXPECT_EQ(r.triangles, m.triangles);
    ASSERT_EQ(r.vertex_count(), m.vertex_count());
    for (std::size_t i = 0; i < m.vertex_count(); ++i)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(r.positions[i][c], static_cast<float>(m.positions[i][c]));
  }
}

TEST_F(MeshIo, OffCoordinatesAreReadAsDoubles) {
  const std::string off =
      write_text("exact.off", "OFF\n3 1 0\n0.1 0.2 0.30000000000000004\n1e-300 1e-400 0\n0 1 0\n3 0 1 2\n");
  const Mesh m = read_mesh(off);
  EXPECT_EQ(m.positions[0], (glm::dvec3{0.1, 0.2, 0.30000000000000004}));
  EXPECT_EQ(m.positions[1].x, 1e-300);
  EXPECT_EQ(m.positions[1].y, 0.0);  // underflow reads as zero
}

TEST_F(MeshIo, StlRoundTripKeepsTheTriangles) {
  // STL has no shared vertices: the reader merges equal corners in order of first appearance.
  const Mesh m = awkward_capsule();
  write_mesh(path("m.stl"), m);
  const Mesh r = read_mesh(path("m.stl"));
  EXPECT_EQ(r.vertex_count(), m.vertex_count());
  EXPECT_EQ(r.face_count(), m.face_count());
  EXPECT_EQ(geometric_triangles(r), geometric_triangles(m));
}

TEST_F(MeshIo, PolygonsAreFanTriangulatedInFileOrder) {
  const Mesh off = read_mesh(kFixtures + "cube_quads.off");
  ASSERT_EQ(off.face_count(), 12u);
  // First quad in the file: 1 3 4 2 -> (1 3 4), (1 4 2).
  EXPECT_EQ(off.triangles[0], (std::array<int, 3>{1, 3, 4}));
  EXPECT_EQ(off.triangles[1], (std::array<int, 3>{1, 4, 2}));
  const Mesh obj = read_mesh(kFixtures + "cube_quads.obj");
  const Mesh ply = read_mesh(kFixtures + "cube_quads_binary.ply");
  EXPECT_EQ(obj.triangles, off.triangles);
  EXPECT_EQ(ply.triangles, off.triangles);
}

TEST_F(MeshIo, VertexOrderOfTheFileIsKept) {
  const std::vector<glm::dvec3> expected{{1, 1, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0},
                                   {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  for (const std::string name : {"cube_quads.obj", "cube_quads.off", "cube_quads_binary.ply"}) {
    SCOPED_TRACE(name);
    const Mesh m = read_mesh(kFixtures + name);
    EXPECT_EQ(m.positions, expected);
    double six_volume = 0;
    for (const auto& t : m.triangles) six_volume += glm::dot(m.positions[t[0]], glm::cross(m.positions[t[1]], m.positions[t[2]]));
    EXPECT_DOUBLE_EQ(six_volume / 6, 1.0);  // outward, as in the file
  }
}

TEST_F(MeshIo, UnusedVerticesKeepTheirPlace) {
  const std::string obj = write_text("t.obj", "v 9 9 9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 8 8 8\nf 2 3 4\n");
  const Mesh m = read_mesh(obj);
  EXPECT_EQ(m.vertex_count(), 5u);
  EXPECT_EQ(m.positions[0], (glm::dvec3{9, 9, 9}));
  EXPECT_EQ(m.triangles, (std::vector<std::array<int, 3>>{{1, 2, 3}}));
  for (const std::string name : {"t.off", "t.ply"}) {
    write_mesh(path(name), m);
    const Mesh r = read_mesh(path(name));
    EXPECT_EQ(r.positions, m.positions);
    EXPECT_EQ(r.triangles, m.triangles);
  }
}

TEST_F(MeshIo, ObjTextureCoordinatesAndNormalsAreCarriedPerCorner) {
  const Mesh m = read_mesh(kFixtures + "cube_quads.obj");
  ASSERT_EQ(m.uvs.size(), 4u);
  ASSERT_EQ(m.normals.size(), 6u);
  ASSERT_EQ(m.uv_triangles.size(), m.face_count());
  ASSERT_EQ(m.normal_triangles.size(), m.face_count());
  // Quad corners carry vt 1 2 3 4 -> triangles (1 2 3), (1 3 4); normals one per quad.
  EXPECT_EQ(m.uv_triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(m.uv_triangles[1], (std::array<int, 3>{0, 2, 3}));
  for (std::size_t t = 0; t < m.face_count(); ++t) {
    const int quad = static_cast<int>(t / 2);
    EXPECT_EQ(m.normal_triangles[t], (std::array<int, 3>{quad, quad, quad}));
  }
  // Vertex 0 (1,1,1) has three different normals at its corners: per-corner, not per-vertex.
  std::set<int> normals_at_vertex_0;
  for (std::size_t t = 0; t < m.face_count(); ++t)
    for (int k = 0; k < 3; ++k)
      if (m.triangles[t][k] == 0) normals_at_vertex_0.insert(m.normal_triangles[t][k]);
  EXPECT_EQ(normals_at_vertex_0.size(), 3u);

  write_mesh(path("cube.obj"), m);
  const Mesh r = read_mesh(path("cube.obj"));
  EXPECT_EQ(r.positions, m.positions);
  EXPECT_EQ(r.triangles, m.triangles);
  EXPECT_EQ(r.uvs, m.uvs);
  EXPECT_EQ(r.uv_triangles, m.uv_triangles);
  EXPECT_EQ(r.normals, m.normals);
  EXPECT_EQ(r.normal_triangles, m.normal_triangles);
  EXPECT_NE(slurp(path("cube.obj")).find("f 2/1/1 4/2/1 5/3/1\n"), std::string::npos);
}

TEST_F(MeshIo, ObjWithOnlyUvsOrOnlyNormalsRoundTrips) {
  Mesh m = make_uv_sphere(1, 4, 5);
  Mesh uv_only = m, normal_only = m;
  for (std::size_t i = 0; i < m.vertex_count(); ++i) uv_only.uvs.push_back({0.25 * i, 1.0 / (i + 1)});
  uv_only.uv_triangles = m.triangles;
  normal_only.normals = m.positions;
  normal_only.normal_triangles = m.triangles;
  write_mesh(path("uv.obj"), uv_only);
  write_mesh(path("n.obj"), normal_only);
  EXPECT_NE(slurp(path("uv.obj")).find("f 1/1 2/2 3/3\n"), std::string::npos);
  EXPECT_NE(slurp(path("n.obj")).find("f 1//1 2//2 3//3\n"), std::string::npos);
  const Mesh a = read_mesh(path("uv.obj")), b = read_mesh(path("n.obj"));
  EXPECT_EQ(a.uvs, uv_only.uvs);
  EXPECT_EQ(a.uv_triangles, uv_only.uv_triangles);
  EXPECT_TRUE(a.normals.empty());
  EXPECT_EQ(b.normals, normal_only.normals);
  EXPECT_EQ(b.normal_triangles, normal_only.normal_triangles);
  EXPECT_TRUE(b.uvs.empty());
}

TEST_F(MeshIo, ObjDialectsAreRead) {
  // Negative (relative) indices, comments, CRLF, tabs, 3D texture coordinates, vertex colours,
  // groups and materials that are ignored.
  const std::string obj = write_text("d.obj",
                                     "mtllib none.mtl\r\no thing\r\nv 0 0 0 1 0 0\r\nv 1 0 0\r\nv 0 1 0  # tip\r\n"
                                     "v\t0\t0\t1\r\nvt 0.5 0.5 0\r\ng side\r\nusemtl skin\r\ns 1\r\n"
                                     "f -4/-1 -2/-1 -3/-1\r\nf 1/1 2/1 4/1\r\nf 1/1 4/1 3/1\r\nf 2/1 3/1 4/1\r\n");
  const Mesh m = read_mesh(obj);
  EXPECT_EQ(m.vertex_count(), 4u);
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 2, 1}));
  EXPECT_EQ(m.uvs, (std::vector<std::array<double, 2>>{{0.5, 0.5}}));
}

TEST_F(MeshIo, OffDialectsAreRead) {
  // Comments anywhere, counts on the header line, colours after coordinates and indices, CRLF.
  const std::string off = write_text("d.off",
                                     "# made by hand\r\nCOFF 4 4 6 # counts here\r\n\r\n0 0 0 255 0 0 255\r\n"
                                     "1 0 0 0 255 0 255\r\n# a comment between vertices\r\n0 1 0 0 0 255 255\r\n"
                                     "0 0 1 9 9 9 255\r\n3 0 2 1 1.0 0.0 0.0\r\n3 0 1 3\r\n3 0 3 2\r\n3\t1 2 3\r\n");
  const Mesh m = read_mesh(off);
  EXPECT_EQ(m.positions, (std::vector<glm::dvec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
  EXPECT_EQ(m.triangles, (std::vector<std::array<int, 3>>{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}));
}

TEST_F(MeshIo, ExtensionIsCaseInsensitive) {
  write_mesh(path("UPPER.OBJ"), make_uv_sphere(1, 3, 4));
  EXPECT_EQ(read_mesh(path("UPPER.OBJ")).vertex_count(), 10u);
}

TEST_F(MeshIo, WriteReplacesTheFileAndLeavesNoTemporaryFile) {
  write_text("m.obj", "old content\n");
  write_mesh(path("m.obj"), make_uv_sphere(1, 3, 4));
  EXPECT_EQ(read_mesh(path("m.obj")).vertex_count(), 10u);
  write_mesh(path("m.off"), make_uv_sphere(1, 3, 4));
  EXPECT_EQ(files(), (std::set<std::string>{"m.obj", "m.off"}));
}

TEST_F(MeshIo, WritesInTheCurrentFolderWhenGivenABareName) {
  const fs::path before = fs::current_path();
  fs::current_path(dir_);
  write_mesh("bare.obj", make_uv_sphere(1, 3, 4));
  fs::current_path(before);
  EXPECT_EQ(files(), (std::set<std::string>{"bare.obj"}));
}

TEST_F(MeshIo, OpenMeshStaysQuiet) {
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  EXPECT_THROW(read_mesh(kFixtures + "fin_nonmanifold.off"), InputError);
  write_mesh(path("m.stl"), make_uv_sphere(1, 3, 4));
  read_mesh(path("m.stl"));
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace handrig
