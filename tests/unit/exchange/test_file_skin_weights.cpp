// The mesh file's own skin weights (MeshFileInfo::skin_weights, file_skin_weights.h): a hand of the
// family written with blended weights and WebXR names reads back, per vertex of the file's order,
// with the same weights under the hand's joint names; tips and unknown joints are mapped as the
// skeleton maps them.
#include <gtest/gtest.h>

#include <map>

#include "exchange/file_skin_weights.h"
#include "exchange/mesh_formats.h"
#include "mesh/mesh_io.h"
#include "support/hand_family.h"
#include "support/temp_dir.h"

namespace handrig::exchange {
namespace {

class FileSkinWeights : public testing::TempDirTest {};

TEST_F(FileSkinWeights, AFamilyHandsBlendedWeightsReadBackByTheHandsJointNames) {
  register_exchange_formats();
  const testing::FamilyHand hand = testing::bundled_family_hand(HANDRIG_SOURCE_DIR, 1200);
  const auto written = testing::blended_weights(hand);
  int blended = 0;
  for (const auto& w : written) blended += w.size() == 2;
  EXPECT_GT(blended, static_cast<int>(written.size()) / 10);  // plausible: a band at every joint
  testing::write_skinned_gltf(path("hand.glb"), hand, testing::webxr_name, {}, testing::FamilyWeights::blended);
  const MeshFile file = read_mesh_file(path("hand.glb"));
  ASSERT_EQ(file.info.skin_weights.size(), hand.mesh.vertex_count());
  const auto read = file_skin_weights(file.info);
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t v = 0; v < read.size(); ++v) {
    std::map<std::string, double> a, b;
    for (const auto& [n, w] : written[v]) a[n] += w;
    for (const auto& [n, w] : read[v]) b[n] += w;
    ASSERT_EQ(a.size(), b.size()) << v;
    for (const auto& [n, w] : a) EXPECT_NEAR(b[n], w, 1e-6) << v << " " << n;  // stored as floats
  }
}

TEST_F(FileSkinWeights, TheSameWeightsReadBackThroughAssimpFromFbx) {
  // Assimp may reorder or split the vertices: each FBX vertex is matched to the written vertex at
  // its position (to float precision), and its weights compared by joint name.
  register_exchange_formats();
  const testing::FamilyHand hand = testing::bundled_family_hand(HANDRIG_SOURCE_DIR, 1200);
  const auto written = testing::blended_weights(hand);
  testing::write_skinned_gltf(path("hand.glb"), hand, testing::webxr_name, {}, testing::FamilyWeights::blended);
  ASSERT_TRUE(testing::convert_with_assimp(path("hand.glb"), path("hand.fbx"), "fbxa", {}));
  const MeshFile file = read_mesh_file(path("hand.fbx"));
  const auto read = file_skin_weights(file.info);
  ASSERT_EQ(read.size(), file.mesh.vertex_count());
  const auto diagonal = [](const std::vector<glm::dvec3>& p) {
    glm::dvec3 lo = p[0], hi = p[0];
    for (const glm::dvec3& x : p) lo = glm::min(lo, x), hi = glm::max(hi, x);
    return glm::distance(lo, hi);
  };
  const double scale = diagonal(file.mesh.positions) / diagonal(hand.mesh.positions);  // the file's units
  std::size_t matched = 0;
  for (std::size_t v = 0; v < read.size(); ++v) {
    std::size_t best = 0;
    for (std::size_t w = 1; w < hand.mesh.vertex_count(); ++w)
      if (glm::distance(hand.mesh.positions[w] * scale, file.mesh.positions[v]) < glm::distance(hand.mesh.positions[best] * scale, file.mesh.positions[v]))
        best = w;
    if (glm::distance(hand.mesh.positions[best] * scale, file.mesh.positions[v]) > 1e-5 * scale) continue;
    ++matched;
    std::map<std::string, double> a, b;
    for (const auto& [n, w] : written[best]) a[n] += w;
    for (const auto& [n, w] : read[v]) b[n] += w;
    ASSERT_EQ(a.size(), b.size()) << v;
    for (const auto& [n, w] : a) EXPECT_NEAR(b[n], w, 1e-5) << v << " " << n;
  }
  EXPECT_EQ(matched, read.size());
}

TEST(FileSkinWeightsMapping, TipsGoToTheirDigitsLastJointAndUnknownJointsToNone) {
  MeshFileInfo info;
  info.joints = {{"index-finger-tip", -1, {}}, {"thumb-tip", -1, {}}, {"Forearm_Roll", -1, {}}, {"B_Idx1", -1, {}}};
  info.skin_weights = {{{0, 0.5}, {1, 0.25}, {2, 0.25}}, {{3, 1.0}}};
  const auto named = file_skin_weights(info, {{"B_Idx1", "index_mcp"}});
  ASSERT_EQ(named.size(), 2u);
  EXPECT_EQ(named[0][0].first, "index_dip");
  EXPECT_EQ(named[0][1].first, "thumb_ip");
  EXPECT_EQ(named[0][2].first, "");
  EXPECT_EQ(named[1][0].first, "index_mcp");
  EXPECT_DOUBLE_EQ(named[1][0].second, 1.0);
}

}  // namespace
}  // namespace handrig::exchange
