// Parts of the correctives (src/bake/correctives.h, baked_skin.h) on the bundled hand's skeleton:
// which joints are a joint's neighbours (the digits beside it), the region of a vertex keeps to one
// chain of joints, a table over two joints' DOFs, and the sample's grid of a joint's two DOFs.
#include <gtest/gtest.h>

#include <algorithm>

#include "bake/correctives.h"
#include "bake/sample_poses.h"
#include "rig/skeleton_file.h"

namespace handrig {
namespace {

class HandSkeleton : public ::testing::Test {
 protected:
  HandSkeleton() : s_(read_skeleton(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.skeleton.json")) {}
  int j(const std::string& name) const { return *s_.find(name); }
  std::vector<int> neighbours(const std::string& name) const {
    std::vector<int> n = neighbour_joints(s_, j(name));
    std::sort(n.begin(), n.end());
    return n;
  }
  Skeleton s_;
};

TEST_F(HandSkeleton, NeighboursAreTheJointsOfTheDigitsBeside) {
  EXPECT_EQ(neighbours("index_mcp"), std::vector<int>{j("middle_mcp")});
  std::vector<int> middle{j("index_mcp"), j("ring_mcp")};
  std::sort(middle.begin(), middle.end());
  EXPECT_EQ(neighbours("middle_mcp"), middle);
  EXPECT_EQ(neighbours("pinky_mcp"), std::vector<int>{j("ring_mcp")});
  EXPECT_TRUE(neighbours("index_pip").empty());  // no cousins: each PIP's grandparent is its own CMC
  EXPECT_TRUE(neighbours("index_cmc").empty());  // siblings, not neighbours: no grandparent
  EXPECT_TRUE(neighbours("wrist").empty());
}

TEST_F(HandSkeleton, ARegionKeepsToTheChainOfTheHeaviestJoint) {
  // A vertex on the index side of the thumb's web: 3% on thumb_ip, deeper than index_mcp.
  BakedWeights w;
  w.influences = 4;
  w.joints = {j("index_mcp"), j("index_cmc"), j("thumb_mcp"), j("thumb_ip"),  // the web
              j("index_pip"), j("index_mcp"), -1, -1};                          // a PIP crease
  w.weights = {0.51, 0.45, 0.01, 0.03, 0.4, 0.6, 0, 0};
  const std::vector<int> regions = corrective_regions(s_, w);
  EXPECT_EQ(regions[0], j("index_mcp"));
  EXPECT_EQ(regions[1], j("index_pip"));  // the deepest of the chain
}

TEST_F(HandSkeleton, ATableOverTwoJointsIsBilinearInTheirAngles) {
  CorrectiveDriver d;
  d.joint = j("ring_mcp");
  d.dof = 0;
  d.angles = {0, 90};
  d.joint2 = j("pinky_mcp");
  d.dof2 = 0;
  d.angles2 = {-20, 0, 90};
  d.values = {1, 0, 2,   // ring at 0
              3, 5, 7};  // ring at 90
  JointAngles a = s_.rest_angles();
  EXPECT_DOUBLE_EQ(evaluate_driver(d, a), 0);  // both at 0
  a[j("pinky_mcp")][0] = 90;
  EXPECT_DOUBLE_EQ(evaluate_driver(d, a), 2);
  a[j("ring_mcp")][0] = 45;
  a[j("pinky_mcp")][0] = 45;
  EXPECT_DOUBLE_EQ(evaluate_driver(d, a), 0.5 * (0 + 2) * 0.5 + 0.5 * (5 + 7) * 0.5);
  a[j("ring_mcp")][1] = 20;  // another DOF of the joint: no effect
  a[j("middle_mcp")][0] = 60;
  EXPECT_DOUBLE_EQ(evaluate_driver(d, a), 3.5);
  a[j("ring_mcp")][0] = 200;  // beyond the ends: held
  a[j("pinky_mcp")][0] = -50;
  EXPECT_DOUBLE_EQ(evaluate_driver(d, a), 3);
}

TEST_F(HandSkeleton, TheSampleHoldsEachJointsTwoDofsTogether) {
  const std::vector<JointAngles> poses = sample_poses(s_, 0, 1);
  for (std::size_t k = 0; k < s_.size(); ++k) {
    const std::vector<Dof>& dofs = s_.joint(k).dofs;
    if (dofs.size() != 2) continue;
    for (const double a : {dofs[0].min, dofs[0].max})
      for (const double b : {dofs[1].min, dofs[1].max}) {
        if (a == 0 || b == 0) continue;
        EXPECT_TRUE(std::any_of(poses.begin(), poses.end(), [&](const JointAngles& p) {
          if (p[k][0] != a || p[k][1] != b) return false;
          for (std::size_t other = 0; other < s_.size(); ++other)
            if (other != k && (p[other][0] != 0 || p[other][1] != 0)) return false;
          return true;
        })) << s_.joint(k).name << " at (" << a << ", " << b << ") alone";
      }
  }
}

}  // namespace
}  // namespace handrig
