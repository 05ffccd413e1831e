// The bake (src/bake) on the one-finger rig: sample poses cover each DOF's range, fitted weights
// are a valid LBS skin that reproduces the rest pose and beats distance weights, correctives
// vanish at rest and reduce the error, and the reported errors are what the skin gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "bake/bake.h"
#include "bake/correctives.h"
#include "bake/sample_poses.h"
#include "bake/skin_fit.h"
#include "rig/rig_file.h"
#include "support/rig_fixtures.h"

namespace handrig {
namespace {

class FingerBake : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    loaded_ = new LoadedRig(load_rig(testing::kFingerRig));
    deformer_ = new RigDeformer(loaded_->rig, loaded_->mesh.positions, 1);
    BakeOptions options;
    options.correctives = 6;
    result_ = new BakeResult(bake_rig(*deformer_, loaded_->mesh.positions, options));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete deformer_;
    delete loaded_;
  }
  static const Skeleton& skeleton() { return loaded_->rig.skeleton; }
  static std::span<const glm::dvec3> rest() { return loaded_->mesh.positions; }

  static LoadedRig* loaded_;
  static RigDeformer* deformer_;
  static BakeResult* result_;
};
LoadedRig* FingerBake::loaded_ = nullptr;
RigDeformer* FingerBake::deformer_ = nullptr;
BakeResult* FingerBake::result_ = nullptr;

TEST_F(FingerBake, SamplePosesCoverEveryDofsLimits) {
  const std::vector<JointAngles> poses = sample_poses(skeleton(), 5, 1);
  for (std::size_t j = 0; j < skeleton().size(); ++j)
    for (std::size_t d = 0; d < skeleton().joint(j).dofs.size(); ++d) {
      const Dof& dof = skeleton().joint(j).dofs[d];
      for (const double a : {dof.min, dof.max})
        EXPECT_TRUE(std::any_of(poses.begin(), poses.end(), [&](const JointAngles& p) { return p[j][d] == a; }))
            << skeleton().joint(j).name << "." << dof.name << " never at " << a;
    }
  const std::vector<JointAngles> a = random_poses(skeleton(), 20, 3), b = random_poses(skeleton(), 20, 3);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, random_poses(skeleton(), 20, 4));
  for (const JointAngles& p : a)
    for (std::size_t j = 0; j < skeleton().size(); ++j)
      for (std::size_t d = 0; d < skeleton().joint(j).dofs.size(); ++d) {
        EXPECT_GE(p[j][d], skeleton().joint(j).dofs[d].min);
        EXPECT_LE(p[j][d], skeleton().joint(j).dofs[d].max);
      }
}

TEST_F(FingerBake, CandidatesAreTheJointsOfTheNaturalNeighbours) {
  const std::vector<VertexCandidates> c = candidate_joints(*deformer_);
  ASSERT_EQ(c.size(), rest().size());
  // A vertex at the tip, far beyond the pip joint (y = 5), is moved by pip's points.
  const auto tip = std::max_element(rest().begin(), rest().end(), [](const glm::dvec3& a, const glm::dvec3& b) { return a.y < b.y; });
  const VertexCandidates& t = c[tip - rest().begin()];
  EXPECT_NE(std::find(t.joints.begin(), t.joints.end(), *skeleton().find("pip")), t.joints.end());
  for (const VertexCandidates& v : c) {
    double total = 0;
    for (const double p : v.prior) total += p;
    EXPECT_NEAR(total, 1, 1e-12);
  }
}

TEST_F(FingerBake, WeightsAreAValidSkin) {
  const BakedWeights& w = result_->skin.weights;
  ASSERT_EQ(w.vertex_count(), rest().size());
  EXPECT_EQ(w.influences, 4);
  for (std::size_t v = 0; v < w.vertex_count(); ++v) {
    double total = 0;
    for (int k = 0; k < 4; ++k) {
      const double x = w.weights[v * 4 + k];
      EXPECT_GE(x, 0);
      EXPECT_GE(w.joints[v * 4 + k], -1);
      EXPECT_LT(w.joints[v * 4 + k], static_cast<int>(skeleton().size()));
      total += x;
    }
    EXPECT_NEAR(total, 1, 1e-12);
  }
}

TEST_F(FingerBake, RestPoseIsReproduced) {
  std::vector<glm::dvec3> out(rest().size());
  evaluate_baked_skin(result_->skin, rest(), skeleton(), skeleton().rest_angles(), true, out);
  for (std::size_t v = 0; v < out.size(); ++v) EXPECT_LT(distance(out[v], rest()[v]), 1e-9 * result_->report.hand_size);
  for (const Corrective& c : result_->skin.correctives) EXPECT_NEAR(corrective_weight(c, skeleton().rest_angles()), 0, 1e-12);
}

TEST_F(FingerBake, FittedBeatsDistanceWeightsAndCorrectivesHelp) {
  const BakeReport& r = result_->report;
  ASSERT_TRUE(r.distance);
  EXPECT_GT(r.fitted.mean, 0);
  EXPECT_LT(r.fitted.mean * 2, r.distance->mean) << "fitted " << r.fitted.mean << ", distance " << r.distance->mean;
  EXPECT_LT(r.corrected.mean, r.fitted.mean);
  EXPECT_LE(r.corrected.mean, r.corrected.worst);
  EXPECT_EQ(result_->skin.correctives.size(), 6u);
}

TEST_F(FingerBake, ReportedErrorsAreWhatTheSkinGivesOnTheHeldOutPoses) {
  BakeOptions options;
  const std::vector<JointAngles> held = random_poses(skeleton(), options.held_out, options.seed + 1);
  const SkinError e = measure_skin_error(*deformer_, rest(), result_->skin, true, held);
  EXPECT_DOUBLE_EQ(e.mean, result_->report.corrected.mean);
  EXPECT_DOUBLE_EQ(e.worst, result_->report.corrected.worst);
  // And they are not the error on the poses fitted to, which is smaller.
  const SkinError fitted = measure_skin_error(*deformer_, rest(), result_->skin, false, sample_poses(skeleton(), 0, 1));
  EXPECT_LT(fitted.mean, result_->report.fitted.mean * 1.5);
}

TEST_F(FingerBake, EightInfluencesAreAtLeastAsGoodAsFour) {
  BakeOptions options;
  options.influences = 8;
  options.correctives = 0;
  const BakeResult eight = bake_rig(*deformer_, rest(), options);
  EXPECT_EQ(eight.skin.weights.influences, 8);
  EXPECT_TRUE(eight.skin.correctives.empty());
  EXPECT_LE(eight.report.fitted.mean, result_->report.fitted.mean * 1.0001);
}

TEST_F(FingerBake, EachVertexBelongsToOneRegion) {
  const std::vector<int> regions = corrective_regions(skeleton(), result_->skin.weights);
  std::map<int, int> count;
  for (const int r : regions) ++count[r];
  EXPECT_EQ(count.size(), 2u);  // mcp and pip both have skin of their own
  for (const Corrective& c : result_->skin.correctives) {
    ASSERT_EQ(c.vertices.size(), c.deltas.size());
    for (const int v : c.vertices) EXPECT_EQ(regions[v], c.joint);
    EXPECT_FALSE(c.drivers.empty());
  }
}

}  // namespace
}  // namespace handrig
