// Every class of bad mesh file, and every failed write, gives an InputError naming the file.
#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "dffd/error.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_io_detail.h"
#include "mesh/primitives.h"

namespace handrig {
namespace {

namespace fs = std::filesystem;

const std::string kFixtures = std::string(HANDRIG_SOURCE_DIR) + "/tests/data/meshes/";

const std::string kTetrahedronObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
const std::string kTetrahedronOff = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const std::string kPlyHeader =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n";

using MeshIoErrors = testing::TempDirTest;

/// The message of the InputError that `f` throws, or a failure note when it does not throw one.
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError thrown>";
}

/// Reading `name` (written with `text`) fails with a message naming the file and containing `what`.
#define EXPECT_READ_ERROR(name, text, what)                              \
  do {                                                                   \
    const std::string file_ = write_text(name, text);                    \
    const std::string message_ = input_error([&] { read_mesh(file_); }); \
    EXPECT_NE(message_.find(name), std::string::npos) << message_;       \
    EXPECT_NE(message_.find(what), std::string::npos) << message_;       \
  } while (0)

TEST_F(MeshIoErrors, TheValidBaselinesRead) {
  EXPECT_EQ(read_mesh(write_text("ok.obj", kTetrahedronObj)).face_count(), 4u);
  EXPECT_EQ(read_mesh(write_text("ok.off", kTetrahedronOff)).face_count(), 4u);
  EXPECT_EQ(
      read_mesh(write_text("ok.ply", kPlyHeader + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"))
          .face_count(),
      4u);
}

TEST_F(MeshIoErrors, MissingFile) {
  const std::string message = input_error([&] { read_mesh(path("absent.obj")); });
  EXPECT_NE(message.find("absent.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("no such file"), std::string::npos) << message;
}

TEST_F(MeshIoErrors, FolderInsteadOfFile) {
  fs::create_directories(path("folder.obj"));
  const std::string message = input_error([&] { read_mesh(path("folder.obj")); });
  EXPECT_NE(message.find("folder.obj: is a folder"), std::string::npos) << message;
}

TEST_F(MeshIoErrors, UnknownExtension) {
  EXPECT_READ_ERROR("hand.fbx", kTetrahedronObj, "unknown mesh format '.fbx'");
  EXPECT_READ_ERROR("noextension", kTetrahedronObj, "has no extension to tell its format");
}

TEST_F(MeshIoErrors, ObjSyntax) {
  EXPECT_READ_ERROR("short_v.obj", "v 0 0\n", "line 1: a vertex needs 3 coordinates");
  EXPECT_READ_ERROR("word.obj", "v 0 0 0\nv 1 zero 0\n", "line 2: 'zero' is not a number");
  EXPECT_READ_ERROR("comma.obj", "v 0,5 0 0\n", "'0,5' is not a number");
  EXPECT_READ_ERROR("short_f.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", "line 3: a face needs at least 3 corners");
  EXPECT_READ_ERROR("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "OBJ indices start at 1");
  EXPECT_READ_ERROR("garbage_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "bad vertex index 'x'");
  EXPECT_READ_ERROR("far_back.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", "points before the first one");
}

TEST_F(MeshIoErrors, ObjIndicesOutOfRange) {
  EXPECT_READ_ERROR("v_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
                    "line 4: vertex 4 does not exist (there are 3)");
  EXPECT_READ_ERROR("vt_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/2\n",
                    "texture coordinate 2 does not exist");
  EXPECT_READ_ERROR("vn_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n",
                    "normal 1 does not exist (there are 0)");
}

TEST_F(MeshIoErrors, ObjExtrasOnSomeCornersOrFacesOnly) {
  EXPECT_READ_ERROR("corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2 3/1\n",
                    "line 5: some corners of this face");
  EXPECT_READ_ERROR("faces.obj", kTetrahedronObj + "vt 0 0\nf 2/1 4/1 3/1\n", "on every face or on none");
}

TEST_F(MeshIoErrors, NoVerticesOrNoFaces) {
  EXPECT_READ_ERROR("empty.obj", "", "has no vertices");
  EXPECT_READ_ERROR("comments.obj", "# nothing\n\n", "has no vertices");
  EXPECT_READ_ERROR("cloud.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "has no faces");
  EXPECT_READ_ERROR("cloud.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces");
  EXPECT_READ_ERROR("empty.off", "OFF\n0 0 0\n", "has no vertices");
  EXPECT_READ_ERROR("empty.stl", "solid empty\nendsolid empty\n", "has no vertices");
  EXPECT_READ_ERROR("cloud.ply",
                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                    "end_header\n0 0 0\n1 0 0\n0 1 0\n",
                    "no faces");
}

TEST_F(MeshIoErrors, NonFiniteCoordinates) {
  EXPECT_READ_ERROR("nan.obj", "v 0 0 nan\n", "line 1: non-finite number 'nan'");
  EXPECT_READ_ERROR("inf.obj", "v 0 0 0\nv 0 -inf 0\n", "line 2: non-finite number '-inf'");
  EXPECT_READ_ERROR("huge.obj", "v 1e999 0 0\n", "out of range");
  EXPECT_READ_ERROR("nan_vt.obj", "v 0 0 0\nvt nan 0\n", "non-finite");
  EXPECT_READ_ERROR("huge.off", "OFF\n4 4 0\n0 0 0\n1e999 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                    "line 4: number '1e999' is out of range");
  EXPECT_READ_ERROR("nan.off", "OFF\n4 4 0\n0 0 0\nnan 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                    "line 4: non-finite number 'nan'");
  // OpenMesh's PLY reader misread, and hung on, "nan": handrig reads PLY itself.
  EXPECT_READ_ERROR("nan.ply", kPlyHeader + "0 0 0\nnan 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                    "line 11 (vertex 1): non-finite number 'nan'");
  EXPECT_READ_ERROR("huge.ply", kPlyHeader + "0 0 0\n1e999 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                    "line 11 (vertex 1): number '1e999' is out of range");
}

TEST_F(MeshIoErrors, RepeatedOrMissingVertexInAFace) {
  EXPECT_READ_ERROR("repeat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2 3\n", "line 4: the face uses vertex 2 twice");
  EXPECT_READ_ERROR("repeat.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 1\n",
                    "line 7: the face uses vertex 1 twice");
  EXPECT_READ_ERROR("range.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 7\n",
                    "line 7: vertex 7 does not exist (there are 3)");
  EXPECT_READ_ERROR("short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "the face lists fewer than 4 vertices");
  EXPECT_READ_ERROR("repeat.ply", kPlyHeader + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 2\n",
                    "line 17 (face 3): the face uses vertex 2 twice");
}

TEST_F(MeshIoErrors, MalformedFiles) {
  EXPECT_READ_ERROR("truncated.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n", "ends after 2 of the 4 vertices it declares");
  EXPECT_READ_ERROR("few_faces.off", kTetrahedronOff.substr(0, kTetrahedronOff.size() - 8),
                    "ends after 3 of the 4 faces");
  EXPECT_READ_ERROR("words.off", "OFF\nfour four zero\n", "line 2: bad vertex count 'four'");
  EXPECT_READ_ERROR("counts.off", "OFF\n", "needs the vertex and face counts");
  EXPECT_READ_ERROR("garbage.off", "not an off file\n", "is not an OFF file");
  EXPECT_READ_ERROR("binary.off", "OFF BINARY\n", "binary OFF is not supported");
  EXPECT_READ_ERROR("4d.off", "4OFF\n1 0 0\n0 0 0 0\n", "4D and n-dimensional OFF files are not supported");
  EXPECT_READ_ERROR("garbage.ply", "this is not a ply file\n", "is not a PLY file");
  EXPECT_READ_ERROR("truncated.ply", kPlyHeader + "0 0 0\n1 0 0\n", "need at least 32 bytes, but only 12 follow");
  EXPECT_READ_ERROR("beyond_float.ply",
                    kPlyHeader + "0 0 0\n1e39 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                    "line 11 (vertex 1): number '1e39' is out of range");
  EXPECT_READ_ERROR("garbage.stl", "xyz", "is not an STL file");
}

TEST_F(MeshIoErrors, NonManifoldEdge) {
  // Three triangles on one edge: OpenMesh would duplicate the third one's vertices.
  const std::string fin_obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n";
  EXPECT_READ_ERROR("fin.obj", fin_obj, "non-manifold: the face on line 8");
  const std::string message = input_error([&] { read_mesh(kFixtures + "fin_nonmanifold.off"); });
  EXPECT_NE(message.find("fin_nonmanifold.off: non-manifold"), std::string::npos) << message;
  EXPECT_READ_ERROR("fin.ply",
                    "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 3\nproperty list uchar int vertex_indices\nend_header\n"
                    "0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n",
                    "non-manifold");
  EXPECT_READ_ERROR("fin.stl",
                    "solid fin\n"
                    "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
                    "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 0 0 0\nvertex 0 -1 0\nendloop\nendfacet\n"
                    "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
                    "endsolid fin\n",
                    "non-manifold");
}

TEST_F(MeshIoErrors, InconsistentOrientation) {
  // Tetrahedron with its last face flipped: that face's edges run the same way as its neighbours'.
  const std::string flipped = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 4 3\n";
  EXPECT_READ_ERROR("flipped.obj", flipped, "non-manifold: the face on line 8");
  EXPECT_READ_ERROR("flipped.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 3 2\n",
                    "non-manifold");
}

TEST_F(MeshIoErrors, NonManifoldVertex) {
  // Two closed tetrahedra sharing one vertex.
  const std::string two =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv -1 0 0\nv 0 -1 0\nv 0 0 -1\n"
      "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 1 5 6\nf 1 7 5\nf 1 6 7\nf 5 7 6\n";
  EXPECT_READ_ERROR("bowtie.obj", two, "non-manifold");
}

TEST_F(MeshIoErrors, FanDiagonalMakesANonManifoldEdge) {
  // The quad's fan diagonal 1-3 is also an edge of two other triangles: a non-manifold triangle mesh.
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\nv 0.5 0.5 -1\n"
      "f 1 2 3 4\nf 1 3 5\nf 3 1 6\n";
  EXPECT_READ_ERROR("diagonal.obj", obj, "non-manifold: the face on line");
}

TEST_F(MeshIoErrors, WriteUnknownExtension) {
  const std::string message = input_error([&] { write_mesh(path("out.fbx"), make_uv_sphere(1, 3, 4)); });
  EXPECT_NE(message.find("out.fbx: unknown mesh format"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(path("out.fbx")));
}

TEST_F(MeshIoErrors, WriteIntoAMissingFolder) {
  const std::string target = path("no/such/folder/out.obj");
  const std::string message = input_error([&] { write_mesh(target, make_uv_sphere(1, 3, 4)); });
  EXPECT_NE(message.find("out.obj: cannot be written"), std::string::npos) << message;
}

TEST_F(MeshIoErrors, WriteOverAFolder) {
  fs::create_directories(path("taken.obj"));
  const std::string message = input_error([&] { write_mesh(path("taken.obj"), make_uv_sphere(1, 3, 4)); });
  EXPECT_NE(message.find("taken.obj: cannot be written"), std::string::npos) << message;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);  // no temporary left
}

TEST_F(MeshIoErrors, BadMeshesAreNotWrittenAndTheOldFileIsKept) {
  const std::string target = write_text("keep.obj", "previous\n");
  Mesh nan = make_uv_sphere(1, 3, 4);
  nan.positions[2].y = NAN;
  Mesh range = make_uv_sphere(1, 3, 4);
  range.triangles[1][2] = 99;
  Mesh uv_count = make_uv_sphere(1, 3, 4);
  uv_count.uvs = {{0, 0}};
  uv_count.uv_triangles = {{0, 0, 0}};
  EXPECT_NE(input_error([&] { write_mesh(target, nan); }).find("keep.obj: vertex 2 (counting from 0) has a non-finite"),
            std::string::npos);
  EXPECT_NE(input_error([&] { write_mesh(target, range); }).find("keep.obj: triangle 1 refers to vertex 99 of 10"),
            std::string::npos);
  EXPECT_NE(input_error([&] { write_mesh(target, uv_count); }).find("texture coordinates for 1 of 16 triangles"),
            std::string::npos);
  std::ifstream in(target);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "previous");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(MeshIoErrors, NonManifoldMeshCannotBeWrittenThroughOpenMesh) {
  Mesh fin;
  fin.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fin.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  for (const std::string name : {"fin.off", "fin.ply", "fin.stl"}) {
    const std::string message = input_error([&] { write_mesh(path(name), fin); });
    EXPECT_NE(message.find(name + ": cannot be written as"), std::string::npos) << message;
    EXPECT_NE(message.find("triangle 2"), std::string::npos) << message;
  }
  write_mesh(path("fin.obj"), fin);  // OBJ is written as it is
  EXPECT_TRUE(fs::exists(path("fin.obj")));
}

}  // namespace
}  // namespace handrig

namespace handrig {
namespace {

/// Whether `check` throws an InputError for `mesh`, and its message.
template <class Check>
std::string verdict(Check check, const Mesh& mesh) {
  mesh_io_detail::Origins origins;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) origins.face_of_triangle.push_back(static_cast<int>(t));
  return input_error([&] { check("m.obj", mesh, origins); });
}

TEST(FastManifoldCheck, GivesOpenMeshsVerdictAndMessage) {
  std::vector<Mesh> meshes;
  meshes.push_back(make_uv_sphere(1.0, 12, 40));  // poles of 40 triangles: the sorted path
  Mesh open = meshes[0];
  open.triangles.erase(open.triangles.begin() + 7);
  meshes.push_back(open);
  Mesh flipped = meshes[0];
  std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
  meshes.push_back(flipped);
  Mesh twice = meshes[0];
  twice.triangles.push_back(twice.triangles[5]);
  meshes.push_back(twice);
  Mesh fan;  // one polygon of 30 corners as a fan: an open disc, its first vertex in 28 triangles
  for (int k = 0; k < 30; ++k) fan.positions.push_back({std::cos(k * 0.2), std::sin(k * 0.2), 0});
  for (int k = 1; k + 1 < 30; ++k) fan.triangles.push_back({0, k, k + 1});
  meshes.push_back(fan);
  Mesh bowtie;  // two triangles meeting at one vertex: two fans there
  bowtie.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  bowtie.triangles = {{0, 1, 2}, {0, 3, 4}};
  meshes.push_back(bowtie);
  Mesh pinched = meshes[0];  // two spheres sharing a vertex: two closed fans there
  const Mesh other = make_uv_sphere(1.0, 12, 40);
  const int base = static_cast<int>(pinched.positions.size());
  pinched.positions.insert(pinched.positions.end(), other.positions.begin(), other.positions.end());
  const int shared = pinched.triangles[0][0], theirs = other.triangles[0][0];
  for (auto t : other.triangles) {
    for (int& v : t) v = v == theirs ? shared : v + base;
    pinched.triangles.push_back(t);
  }
  meshes.push_back(pinched);
  std::set<std::string> outcomes;
  for (const Mesh& m : meshes) {
    const std::string slow = verdict(mesh_io_detail::check_manifold, m);
    EXPECT_EQ(verdict(mesh_io_detail::check_manifold_fast, m), slow);
    outcomes.insert(slow);
  }
  EXPECT_GT(outcomes.size(), 2u);  // accepted and refused meshes, not one verdict for all
}

}  // namespace
}  // namespace handrig
