// Hostile mesh files (issue 17): each ends in an InputError naming the file and the place, never a
// crash, a hang, a bad_alloc, silently wrong numbers or OpenMesh's lines on the terminal.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>

#include "dffd/error.h"
#include "mesh/mesh_io.h"
#include "support/temp_dir.h"

namespace handrig {
namespace {

class HostileMeshes : public testing::TempDirTest {
 protected:
  std::string read_error(const std::string& name, const std::string& bytes) const;
};

/// The message of the InputError that reading `bytes` as `name` throws, with stderr checked empty.
std::string HostileMeshes::read_error(const std::string& name, const std::string& bytes) const {
  const std::string file = write_text(name, bytes);
  ::testing::internal::CaptureStderr();
  std::string message = "<no InputError thrown>";
  try {
    read_mesh(file);
  } catch (const InputError& e) {
    message = e.what();
  }
  const std::string chatter = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(chatter, "") << name;
  EXPECT_NE(message.find(name), std::string::npos) << message;
  return message;
}

#define EXPECT_REFUSED(name, bytes, what)                         \
  do {                                                            \
    const std::string message_ = read_error(name, bytes); \
    EXPECT_NE(message_.find(what), std::string::npos) << message_; \
  } while (0)

const std::string kPlyHeader =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
const std::string kPlyBody = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

TEST_F(HostileMeshes, PlyHeadersThatCrashedOrHungOpenMesh) {
  EXPECT_REFUSED("four.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n", "line 3: a property before any element");
  EXPECT_REFUSED("cut.ply", kPlyHeader.substr(0, kPlyHeader.size() - 11), "no end_header");
  EXPECT_REFUSED("huge.ply",
                 "ply\nformat ascii 1.0\nelement vertex 9223372036854775808\nproperty float x\nend_header\n",
                 "line 3: element vertex declares 9223372036854775808 rows, more than handrig reads");
  EXPECT_REFUSED("big.ply",
                 "ply\nformat binary_little_endian 1.0\nelement vertex 3000000000\nproperty float x\nend_header\n",
                 "more than handrig reads");
  EXPECT_REFUSED("short.ply",
                 "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
                 "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n",
                 "need at least 24000000001 bytes, but only 0 follow");
  EXPECT_REFUSED("garbage.ply", "this is not a ply file\n", "is not a PLY file");
  // Rows of no properties take no bytes: 2^31 - 1 of them are passed over, not looped through
  // (libFuzzer's first finding: a timeout).
  const std::string empty_rows = "ply\nformat ascii 1.0\nelement nothing 2147483647\n" + kPlyHeader.substr(kPlyHeader.find("element vertex"));
  EXPECT_EQ(read_mesh(write_text("empty_rows.ply", empty_rows + kPlyBody)).face_count(), 4u);
  EXPECT_REFUSED("truncated.ply", kPlyHeader + "0 0 0\n1 0 0\n", "the file is truncated or its counts are wrong");
}

TEST_F(HostileMeshes, PlyBodiesAreChecked) {
  EXPECT_EQ(read_mesh(write_text("ok.ply", kPlyHeader + kPlyBody)).face_count(), 4u);
  EXPECT_REFUSED("index.ply", kPlyHeader + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 9\n",
                 "line 17 (face 3): vertex 9 does not exist (there are 4)");
  EXPECT_REFUSED("hex.ply", kPlyHeader + "0 0 0\n0x1p3 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                 "'0x1p3' is not a number");
  EXPECT_REFUSED("far.ply", kPlyHeader + "0 0 0\n1e13 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                 "line 11 (vertex 1): number '1e13' is out of range");
}

/// A binary little-endian PLY tetrahedron whose vertex 1 has x = `x`.
std::string binary_ply(float x, bool big_endian = false) {
  std::string out = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  const auto put = [&](std::uint32_t v, int size) {
    for (int i = 0; i < size; ++i) out += static_cast<char>(v >> (8 * (big_endian ? size - 1 - i : i)));
  };
  const float p[4][3] = {{0, 0, 0}, {x, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto& v : p)
    for (const float c : v) put(std::bit_cast<std::uint32_t>(c), 4);
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& t : f) {
    put(3, 1);
    for (const int i : t) put(static_cast<std::uint32_t>(i), 4);
  }
  return out;
}

TEST_F(HostileMeshes, BinaryPlyIsReadInBothByteOrdersAndItsNumbersChecked) {
  for (const bool big : {false, true}) {
    const Mesh m = read_mesh(write_text("tet.ply", binary_ply(2.5f, big)));
    ASSERT_EQ(m.vertex_count(), 4u);
    EXPECT_EQ(m.positions[1].x, 2.5);
    EXPECT_EQ(m.triangles[3], (std::array<int, 3>{1, 2, 3}));
  }
  EXPECT_REFUSED("nan.ply", binary_ply(std::nanf("")), "vertex 1: a coordinate is not a number (NaN)");
  EXPECT_REFUSED("inf.ply", binary_ply(INFINITY), "vertex 1: a coordinate is not finite");
  EXPECT_REFUSED("far.ply", binary_ply(1e20f), "vertex 1: a coordinate is beyond the limit");
  const std::string cut = binary_ply(1);
  EXPECT_REFUSED("cut.ply", cut.substr(0, cut.size() - 1), "truncated");
}

std::string ascii_stl(const std::string& x) {
  return "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex " + x +
         " 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
}

TEST_F(HostileMeshes, AsciiStlNumbersThatOpenMeshReadAsZerosOrOtherNumbers) {
  EXPECT_EQ(read_mesh(write_text("ok.stl", ascii_stl("2"))).positions[1].x, 2.0);
  EXPECT_REFUSED("big.stl", ascii_stl("1e400"), "line 5: number '1e400' is out of range");
  EXPECT_REFUSED("far.stl", ascii_stl("-1e308"), "line 5: number '-1e308' is out of range");
  EXPECT_REFUSED("nan.stl", ascii_stl("nan"), "line 5: non-finite number 'nan'");
  EXPECT_REFUSED("inf.stl", ascii_stl("inf"), "line 5: non-finite number 'inf'");
  EXPECT_REFUSED("hex.stl", ascii_stl("0x1p3"), "line 5: '0x1p3' is not a number");
  EXPECT_REFUSED("word.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendfacet\n", "line 5: expected 'vertex'");
  EXPECT_REFUSED("open.stl", "solid t\n", "ends without 'endsolid'");
}

TEST_F(HostileMeshes, AsciiStlKeepsItsNumbersAtFloatPrecision) {
  // A closed tetrahedron; 0.1 is not a float, so it reads as the float nearest to it.
  const std::string tet =
      "solid t\n"
      "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 0.1 0 0\nendloop\nendfacet\n"
      "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
      "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 0 0 0\nouter loop\nvertex 0.1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
      "endsolid t\n";
  const Mesh m = read_mesh(write_text("tet.stl", tet));
  ASSERT_EQ(m.vertex_count(), 4u);
  EXPECT_EQ(m.positions[2].x, static_cast<double>(0.1f));
  EXPECT_EQ(m.face_count(), 4u);
}

TEST_F(HostileMeshes, BinaryStlCountsAreCheckedAgainstTheFileSize) {
  std::string bytes(84, '\0');
  const std::uint32_t n = 2000000000;
  std::memcpy(&bytes[80], &n, 4);
  bytes += std::string(50, '\0');
  EXPECT_REFUSED("claims.stl", bytes, "binary STL declares 2000000000 triangles, which take 100000000084 bytes, but the file has 134");
  std::string nan(84 + 50, '\0');
  nan[80] = 1;
  const float bad = std::nanf("");
  std::memcpy(&nan[84 + 12 + 4], &bad, 4);
  EXPECT_REFUSED("nan.stl", nan, "triangle 0 (counting from 0): a coordinate is not a number (NaN)");
}

TEST_F(HostileMeshes, ObjAndOffNumbersFollowTheOneRule) {
  EXPECT_REFUSED("far.obj", "v 0 0 1e13\n", "line 1: number '1e13' is out of range");
  EXPECT_REFUSED("far.off", "OFF\n3 1 0\n0 0 0\n-1e308 0 0\n0 1 0\n3 0 1 2\n", "line 4: number '-1e308' is out of range");
  // A denormal is a number: it is read as itself, not refused and not zeroed.
  const Mesh m = read_mesh(write_text("tiny.obj", "v 4.9e-324 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_EQ(m.positions[0].x, 4.9e-324);
}

TEST_F(HostileMeshes, MessagesShowControlBytesEscaped) {
  const std::string message = read_error("ctl.obj", std::string("v 0 0 \x1b[31mred\n"));
  EXPECT_NE(message.find("'\\x1b[31mred' is not a number"), std::string::npos) << message;
  EXPECT_EQ(message.find('\x1b'), std::string::npos);
}

TEST_F(HostileMeshes, OnlyRegularFilesAreRead) {
  const std::string fifo = path("pipe.obj");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string zero = path("zero.obj");
  std::filesystem::create_symlink("/dev/zero", zero);
  const auto message = [](const std::string& file) {
    try {
      read_mesh(file);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("<no InputError thrown>");
  };
  EXPECT_NE(message(fifo).find("pipe.obj: is a FIFO (named pipe), not a regular file"), std::string::npos) << message(fifo);
  EXPECT_NE(message(zero).find("zero.obj: is a device, not a regular file"), std::string::npos) << message(zero);
}

}  // namespace
}  // namespace handrig
