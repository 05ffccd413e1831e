// RigDeformer::pose through rigid point groups (point_groups.h, grouped_deformer.h) against the
// Deformer's own evaluation of the same control pose, on the bundled hand in several poses,
// inflation weights included; the grouping itself.
#include <gtest/gtest.h>

#include <set>

#include "rig/point_groups.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"

namespace handrig {
namespace {

class BundledHandGroups : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    loaded_ = new LoadedRig(load_rig(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.rig.json"));
    deformer_ = new RigDeformer(loaded_->rig, loaded_->mesh.positions);
  }
  static void TearDownTestSuite() {
    delete deformer_;
    delete loaded_;
  }
  static const Rig& rig() { return loaded_->rig; }
  static double size() {
    glm::dvec3 lo = loaded_->mesh.positions[0], hi = lo;
    for (const glm::dvec3& p : loaded_->mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    return glm::distance(lo, hi);
  }
  static JointAngles angles(std::initializer_list<std::pair<const char*, std::array<double, 2>>> set) {
    JointAngles a = rig().skeleton.rest_angles();
    for (const auto& [name, value] : set) a[*rig().skeleton.find(name)] = value;
    return a;
  }
  static LoadedRig* loaded_;
  static RigDeformer* deformer_;
};
LoadedRig* BundledHandGroups::loaded_ = nullptr;
RigDeformer* BundledHandGroups::deformer_ = nullptr;

TEST_F(BundledHandGroups, PointsWithOneMotionShareAGroup) {
  const PointGroups& g = deformer_->groups();
  const PointMotions& m = deformer_->motions();
  ASSERT_EQ(g.group_of_point.size(), rig().points.size());
  EXPECT_LT(g.motion.size(), rig().points.size() / 4);
  for (std::size_t a = 0; a < m.motions.size(); ++a) {
    const PointMotion& mine = g.motion[g.group_of_point[a]];
    EXPECT_EQ(mine.role, m.motions[a].role);
    if (mine.role != PointMotion::Role::Still) EXPECT_EQ(mine.joints, m.motions[a].joints);
  }
  std::set<std::pair<int, std::vector<int>>> distinct;
  for (const PointMotion& p : g.motion) distinct.insert({static_cast<int>(p.role), p.joints});
  EXPECT_EQ(distinct.size(), g.motion.size());
}

TEST_F(BundledHandGroups, PosedSkinEqualsTheDeformersInSeveralPoses) {
  const double tolerance = 1e-6 * size();
  const std::vector<JointAngles> poses = {
      rig().skeleton.rest_angles(),
      angles({{"index_mcp", {45, 0}}, {"index_pip", {60, 0}}, {"index_dip", {30, 0}}}),
      angles({{"wrist", {30, -10}}, {"middle_mcp", {80, 5}}, {"ring_pip", {90, 0}}, {"pinky_cmc", {10, 0}},
              {"thumb_cmc", {20, 15}}, {"thumb_mcp", {40, 0}}, {"thumb_ip", {50, 0}}}),
      angles({{"index_mcp", {-20, 10}}, {"middle_pip", {100, 0}}, {"ring_cmc", {15, 0}}, {"ring_mcp", {30, -5}}}),
  };
  int inflated = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const ControlPose cp = deformer_->control_pose(poses[k]);
    for (const double w : cp.weights) inflated += w > 1.0 + 1e-9;
    const std::vector<glm::dvec3> reference = deformer_->deformer().deform(cp);
    const std::vector<glm::dvec3> skin = deformer_->pose(poses[k]);
    double worst = 0;
    for (std::size_t v = 0; v < skin.size(); ++v) worst = std::max(worst, glm::distance(skin[v], reference[v]));
    EXPECT_LT(worst, tolerance) << "pose " << k;
    if (k == 0) {  // at rest the grouped rows without weighted neighbours are exact
      const GroupedDeformer& g = deformer_->grouped();
      EXPECT_GT(g.counts().grouped, skin.size() / 2);
    }
  }
  EXPECT_GT(inflated, 3);  // inflation weights other than 1 were exercised
}

TEST_F(BundledHandGroups, GroupMotionsMoveEveryPointAsPosingDoes) {
  const JointAngles a = angles({{"index_mcp", {45, 8}}, {"middle_cmc", {12, 0}}, {"thumb_ip", {40, 0}}});
  const ControlPose cp = deformer_->control_pose(a);
  const std::vector<GroupMotion> motions = group_motions(rig().skeleton, deformer_->groups(), a);
  for (std::size_t k = 0; k < rig().points.size(); ++k) {
    const GroupMotion& m = motions[deformer_->groups().group_of_point[k]];
    EXPECT_EQ(m.rotation, *cp.jacobians[k]);
    EXPECT_EQ(m.rotation * rig().points[k].position + m.translation, cp.positions[k]);
  }
}

}  // namespace
}  // namespace handrig
