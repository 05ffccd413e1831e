// handrig quality's measuring on the test finger (rig_fixtures.h), against values known by hand:
// its length, which segments a bend carries, a skin moved rigidly bone by bone, the rest pose.
#include <gtest/gtest.h>

#include "dffd/error.h"
#include "quality/measured_hand.h"
#include "quality/pose_measures.h"
#include "quality/quality_poses.h"
#include "quality/quality_report.h"
#include "quality/skinning.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"
#include "support/rig_fixtures.h"

namespace handrig::quality {
namespace {

class FingerQuality : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    loaded_ = new LoadedRig(load_rig(testing::kFingerRig));
    hand_ = new MeasuredHand(measured_hand(loaded_->mesh, loaded_->rig.skeleton));
  }
  static void TearDownTestSuite() {
    delete hand_;
    delete loaded_;
  }
  static JointAngles bend(const std::string& joint, double degrees) {
    JointAngles a = hand_->skeleton.rest_angles();
    a[*hand_->skeleton.find(joint)][0] = degrees;
    return a;
  }
  static LoadedRig* loaded_;
  static MeasuredHand* hand_;
};
LoadedRig* FingerQuality::loaded_ = nullptr;
MeasuredHand* FingerQuality::hand_ = nullptr;

TEST_F(FingerQuality, TheFingerIsSevenLongFromItsMcpToItsTipAndHasNoOtherDigits) {
  // The capsule runs from y = -1 to 9, the root joint (mcp) sits at y = 2.
  EXPECT_NEAR(hand_->hand_length, 7.0, 1e-9);
  EXPECT_TRUE(hand_->digits.empty());
  EXPECT_TRUE(hand_->weld.identity());
  EXPECT_EQ(hand_->rest_contacts.intersecting_pairs, 0);
  EXPECT_EQ(hand_->rest_contacts.inside_vertices, 0);
}

TEST_F(FingerQuality, ItsPosesAreAPipAndAnMcpBendOfTheUnnamedDigit) {
  const std::vector<QualityPose> poses = single_bends(hand_->skeleton, std::nullopt, "finger");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].kind, "PIP 90");
  EXPECT_EQ(poses[1].kind, "MCP 90");
  EXPECT_EQ(poses[0].digit, "");
  EXPECT_THROW(single_bends(hand_->skeleton, std::string("index"), "finger"), InputError);
}

TEST_F(FingerQuality, ASkinMovedRigidlyBoneByBoneHasNoRigidityErrorAndKeepsItsWholeVolume) {
  const JointAngles angles = bend("mcp", 90);
  const std::vector<Rigid> world = forward_kinematics(hand_->skeleton, angles);
  std::vector<glm::dvec3> posed;
  for (std::size_t v = 0; v < hand_->rest.vertex_count(); ++v) {
    const int j = hand_->bones.owner[v];
    posed.push_back(j < 0 ? hand_->rest.positions[v] : world[j](hand_->rest.positions[v]));
  }
  const PoseMeasures m = measure_pose(*hand_, angles, world, posed);
  EXPECT_EQ(m.non_finite, 0);
  ASSERT_GE(m.rigidity.vertex, 0);  // the pip's bone rides on the mcp
  EXPECT_EQ(m.rigidity.joint, *hand_->skeleton.find("pip"));
  EXPECT_GT(m.rigidity.measured, 0);
  EXPECT_EQ(m.rigidity.distance, 0.0);
  EXPECT_FALSE(m.crosstalk_measured);  // one digit: no other to disturb
  EXPECT_EQ(m.seams.copies, 0);
  // The heat map: plain (0) on the bent mcp's bone, on its rigid motion (the least measured value)
  // on the pip's far from the crease, hot (1) where a vertex there is pushed off by 1% of the length.
  std::vector<glm::dvec3> pushed = posed;
  const int pip_joint = *hand_->skeleton.find("pip");
  int far = -1;
  for (std::size_t v = 0; v < posed.size(); ++v)
    if (hand_->bones.owner[v] == pip_joint && hand_->rest.positions[v].y > 8) far = static_cast<int>(v);
  ASSERT_GE(far, 0);
  pushed[far] += glm::dvec3(0, 0, 0.01 * hand_->hand_length);
  const std::vector<float> heat = error_heat(*hand_, angles, world, pushed, m, 0.01 * hand_->hand_length);
  std::vector<bool> turned(posed.size(), false);  // the forearm stays: faces across its edge turn over, and are hot
  for (const int f : m.turned_faces)
    for (const int v : hand_->rest.triangles[f]) turned[v] = true;
  for (std::size_t v = 0; v < posed.size(); ++v) {
    const int j = hand_->bones.owner[v];
    if (j == *hand_->skeleton.find("mcp")) EXPECT_EQ(heat[v], turned[v] ? 1.0f : 0.0f) << v;
    if (j == pip_joint && hand_->rest.positions[v].y > 8) EXPECT_FLOAT_EQ(heat[v], static_cast<int>(v) == far ? 1.0f : 1e-4f) << v;
  }
  // A PIP bend carries nothing: the pip is the last joint.
  const JointAngles pip = bend("pip", 90);
  const PoseMeasures p = measure_pose(*hand_, pip, forward_kinematics(hand_->skeleton, pip), hand_->rest.positions);
  EXPECT_EQ(p.rigidity.vertex, -1);
}

TEST_F(FingerQuality, EveryMethodAtRestMeasuresNothing) {
  const RigDeformer dffd(loaded_->rig, loaded_->mesh.positions);
  const VertexWeights w = distance_weights(loaded_->mesh.positions, hand_->skeleton, hand_->bones);
  const std::vector<Method> methods = {
      {"DFFD", [&](const JointAngles& a) { return dffd.pose(a); }},
      {"LBS", [&](const JointAngles& a) { return linear_blend(loaded_->mesh.positions, w, forward_kinematics(hand_->skeleton, a)); }},
      {"DQS", [&](const JointAngles& a) { return dual_quaternion_blend(loaded_->mesh.positions, w, forward_kinematics(hand_->skeleton, a)); }}};
  std::vector<std::string> notes;
  const std::vector<PoseResult> r = measure_poses(*hand_, methods, {{"rest", "", {{"pip", {{"flex", 0.0}}}}}}, notes);
  ASSERT_EQ(r.size(), 1u);
  for (const PoseMeasures& m : r[0].measures) {
    EXPECT_EQ(m.non_finite, 0);
    EXPECT_EQ(m.turned_over, 0);
    EXPECT_NEAR(m.skin_volume, 0, 1e-9);
    EXPECT_EQ(m.bent_volume, 0);  // nothing bent: no segment measured
    EXPECT_EQ(m.intersecting_pairs, 0);
    EXPECT_EQ(m.inside_vertices, 0);
    EXPECT_EQ(m.rigidity.vertex, -1);
  }
  // A 90-degree MCP bend clamps to the finger's limit (90) without a note.
  measure_poses(*hand_, methods, single_bends(hand_->skeleton, std::nullopt, "finger"), notes);
  EXPECT_TRUE(notes.empty());
}

}  // namespace
}  // namespace handrig::quality
