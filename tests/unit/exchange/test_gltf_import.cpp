// glTF import on small files written here as JSON: what is read (node transforms, uvs, normals,
// the skin's joints), and every class of malformed file refused with the file and the element.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "dffd/error.h"
#include "exchange/mesh_formats.h"
#include "mesh/mesh_io.h"
#include "support/temp_dir.h"

namespace handrig {
namespace {

using ::testing::HasSubstr;
using json = nlohmann::json;

std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned v = bytes[i] << 16 | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) | (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += i + 1 < bytes.size() ? k[v >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? k[v & 63] : '=';
  }
  return out;
}

template <class T>
void append(std::vector<unsigned char>& bytes, const std::vector<T>& values) {
  const auto* p = reinterpret_cast<const unsigned char*>(values.data());
  bytes.insert(bytes.end(), p, p + values.size() * sizeof(T));
}

/// A closed tetrahedron: positions (float, 48 bytes), indices (uint16, 24 bytes), uvs (32 bytes);
/// one node translated by (1, 2, 3).
json tetrahedron(std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1},
                 std::vector<std::uint16_t> indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}) {
  std::vector<unsigned char> bytes;
  append(bytes, positions);
  append(bytes, indices);
  append(bytes, std::vector<float>{0, 0, 1, 0, 0, 1, 1, 1});
  json g;
  g["asset"] = {{"version", "2.0"}};
  g["buffers"] = json::array({{{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}}});
  g["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
                                  {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 24}},
                                  {{"buffer", 0}, {"byteOffset", 72}, {"byteLength", 32}}});
  g["accessors"] = json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"},
                                 {"min", {0, 0, 0}}, {"max", {1, 1, 1}}},
                                {{"bufferView", 1}, {"componentType", 5123}, {"count", 12}, {"type", "SCALAR"}},
                                {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}}});
  g["meshes"] = json::array({{{"name", "Tet"},
                              {"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 2}}}, {"indices", 1}}})}}});
  g["nodes"] = json::array({{{"name", "TetNode"}, {"mesh", 0}, {"translation", {1, 2, 3}}}});
  g["scenes"] = json::array({{{"nodes", {0}}}});
  g["scene"] = 0;
  return g;
}

class GltfImport : public testing::TempDirTest {
 protected:
  static void SetUpTestSuite() { exchange::register_exchange_formats(); }
  std::string write(const json& g) const { return write_text("t.gltf", g.dump()); }
  /// The message read_mesh throws for `g`.
  std::string error_of(const json& g, const MeshReadOptions& options = {}) const {
    try {
      read_mesh(write(g), options);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
};

TEST_F(GltfImport, ReadsTrianglesUvsAndTheNodeTransform) {
  const MeshFile file = read_mesh_file(write(tetrahedron()));
  ASSERT_EQ(file.mesh.vertex_count(), 4u);
  ASSERT_EQ(file.mesh.face_count(), 4u);
  EXPECT_EQ(file.mesh.positions[1].x, 2.0);  // 1 + translation 1
  EXPECT_EQ(file.mesh.positions[3].z, 4.0);
  EXPECT_EQ(file.mesh.triangles[0], (std::array<int, 3>{0, 2, 1}));
  ASSERT_EQ(file.mesh.uvs.size(), 4u);
  EXPECT_EQ(file.mesh.uvs[1][1], 1.0);  // glTF's v = 0 is OBJ's v = 1
  EXPECT_EQ(file.info.units, "m");
  EXPECT_EQ(file.info.name, "Tet");
  EXPECT_TRUE(file.info.joints.empty());
}

TEST_F(GltfImport, ReadsTheSkinsJointsWithTheirParents) {
  json g = tetrahedron();
  g["nodes"] = json::array({{{"name", "TetNode"}, {"mesh", 0}, {"skin", 0}},
                            {{"name", "wrist"}, {"translation", {0, 1, 0}}, {"children", {2}}},
                            {{"name", "index-finger-metacarpal"}, {"translation", {0, 2, 0}}}});
  g["scenes"][0]["nodes"] = {0, 1};
  g["skins"] = json::array({{{"joints", {1, 2}}}});
  // Every vertex on joint 0 with weight 1 (no inverse bind matrices: identity).
  std::vector<unsigned char> extra;
  append(extra, std::vector<std::uint8_t>(16, 0));
  std::vector<float> w;
  for (int v = 0; v < 4; ++v) w.insert(w.end(), {1, 0, 0, 0});
  append(extra, w);
  g["buffers"].push_back({{"byteLength", extra.size()}, {"uri", "data:application/octet-stream;base64," + base64(extra)}});
  g["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 0}, {"byteLength", 16}});
  g["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 16}, {"byteLength", 64}});
  g["accessors"].push_back({{"bufferView", 3}, {"componentType", 5121}, {"count", 4}, {"type", "VEC4"}});
  g["accessors"].push_back({{"bufferView", 4}, {"componentType", 5126}, {"count", 4}, {"type", "VEC4"}});
  g["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = 3;
  g["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = 4;
  const MeshFile file = read_mesh_file(write(g));
  ASSERT_EQ(file.info.joints.size(), 2u);
  EXPECT_EQ(file.info.joints[1].name, "index-finger-metacarpal");
  EXPECT_EQ(file.info.joints[1].parent, 0);
  EXPECT_EQ(file.info.joints[1].position.y, 3.0);  // 1 + 2 down the node tree
  // Skinned: placed by joint 0's world matrix (translation 0, 1, 0), not the mesh node's.
  EXPECT_EQ(file.mesh.positions[2].y, 2.0);
}

TEST_F(GltfImport, RefusesAnIndexOutOfRange) {
  EXPECT_THAT(error_of(tetrahedron({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 9})),
              HasSubstr("t.gltf: /meshes/0/primitives/0/indices: index 11 is 9, but the primitive has 4 vertices"));
}

TEST_F(GltfImport, RefusesANonFinitePosition) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THAT(error_of(tetrahedron({0, 0, 0, nan, 0, 0, 0, 1, 0, 0, 0, 1})), HasSubstr("t.gltf: /accessors/0: element 1 is not finite"));
}

TEST_F(GltfImport, RefusesAMeshWithoutTriangles) {
  json g = tetrahedron();
  g["meshes"][0]["primitives"][0]["mode"] = 1;  // lines
  EXPECT_THAT(error_of(g), HasSubstr("t.gltf: /meshes/0: has no triangles"));
}

TEST_F(GltfImport, RefusesASkinWithoutJoints) {
  json g = tetrahedron();
  g["nodes"][0]["skin"] = 0;
  g["skins"] = json::array({{{"joints", json::array()}}});
  EXPECT_THAT(error_of(g), HasSubstr("t.gltf: /skins/0/joints: a skin without joints"));
}

TEST_F(GltfImport, RefusesAnAccessorOutsideItsBufferView) {
  json g = tetrahedron();
  g["accessors"][0]["count"] = 40;
  EXPECT_THAT(error_of(g), HasSubstr("t.gltf: /accessors/0: 40 elements"));
}

TEST_F(GltfImport, RefusesAMissingExternalBuffer) {
  json g = tetrahedron();
  g["buffers"][0]["uri"] = "missing.bin";
  const std::string message = error_of(g);
  EXPECT_THAT(message, HasSubstr("t.gltf: "));
  EXPECT_THAT(message, HasSubstr("missing.bin"));
}

TEST_F(GltfImport, RefusesAFileThatIsNotGltf) {
  EXPECT_THAT(error_of(json::array({1, 2})), HasSubstr("t.gltf: not a readable glTF 2.0 file"));
}

TEST_F(GltfImport, PicksAMeshByNameOrSaysWhichThereAre) {
  json g = tetrahedron();
  g["meshes"].push_back(g["meshes"][0]);
  g["meshes"][1]["name"] = "Other";
  g["nodes"].push_back({{"name", "OtherNode"}, {"mesh", 1}});
  g["scenes"][0]["nodes"] = {0, 1};
  EXPECT_THAT(error_of(g), HasSubstr("several meshes and none skinned ('Tet', 'Other'): choose one by name (--mesh NAME)"));
  EXPECT_EQ(read_mesh_file(write(g), {"Other"}).info.name, "Other");
  EXPECT_THAT(error_of(g, {"Nope"}), HasSubstr("no mesh or node is called 'Nope'"));
}

}  // namespace
}  // namespace handrig

#include "support/hand_family.h"

namespace handrig {
namespace {

/// The family hand written with an embedded checker reads back with the checker as its base colour:
/// its size, the top-left square in the first colour and the next square in the second.
TEST_F(GltfImport, ReadsTheEmbeddedBaseColourTexture) {
  exchange::register_exchange_formats();
  const testing::FamilyHand hand = testing::bundled_family_hand(HANDRIG_SOURCE_DIR, 1200);
  const std::string file = path("checker.glb");
  testing::write_skinned_gltf(file, hand, testing::webxr_name);
  testing::add_checker_texture(file, 64, 4, {200, 10, 10}, {10, 10, 200});
  const MeshFile read = read_mesh_file(file);
  ASSERT_EQ(read.info.base_colour.width, 64);
  ASSERT_EQ(read.info.base_colour.height, 64);
  const auto pixel = [&](int x, int y) {
    const unsigned char* p = &read.info.base_colour.rgba[(static_cast<std::size_t>(y) * 64 + x) * 4];
    return std::array<int, 4>{p[0], p[1], p[2], p[3]};
  };
  EXPECT_EQ(pixel(0, 0), (std::array<int, 4>{200, 10, 10, 255}));
  EXPECT_EQ(pixel(16, 0), (std::array<int, 4>{10, 10, 200, 255}));
  EXPECT_EQ(pixel(16, 16), (std::array<int, 4>{200, 10, 10, 255}));
  EXPECT_EQ(read.mesh.uv_triangles.size(), read.mesh.triangles.size());
}

}  // namespace
}  // namespace handrig
