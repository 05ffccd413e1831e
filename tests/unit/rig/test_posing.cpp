// Pose -> control points -> skin (src/rig/posing.h, rig_deformer.h) on the one-finger rig:
// influenced points and their vertices at the full angle, wrinkle points at half, chains,
// precedence, metacarpal averaging, inflation weights and the bulge they make.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "rig/posing.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"
#include "support/rig_fixtures.h"
#include "support/vec3_expect.h"

namespace handrig {
namespace {

using testing::expect_near;

/// p turned by `degrees` about the line through `center` along `axis`.
glm::dvec3 turned(const glm::dvec3& p, const glm::dvec3& center, const glm::dvec3& axis, double degrees) {
  return center + axis_rotation(axis, degrees) * (p - center);
}

class FingerPose : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { loaded_ = new LoadedRig(load_rig(testing::kFingerRig)); }
  static void TearDownTestSuite() { delete loaded_; }

  const Rig& rig() const { return loaded_->rig; }
  const Mesh& mesh() const { return loaded_->mesh; }
  const Wrinkle& wrinkle(const std::string& name) const { return rig().wrinkles[*rig().wrinkle_index(name)]; }
  int index(int id) const { return *rig().point_index(id); }
  const RigPoint& point(int id) const { return rig().points[index(id)]; }
  JointAngles angles(double mcp_flex, double pip_flex, double mcp_abduct = 0) const {
    JointAngles a = rig().skeleton.rest_angles();
    a[0] = {mcp_flex, mcp_abduct};
    a[1][0] = pip_flex;
    return a;
  }

  static LoadedRig* loaded_;
};
LoadedRig* FingerPose::loaded_ = nullptr;

const glm::dvec3 kFlex{-1, 0, 0};
const glm::dvec3 kMcp{0, 2, 0};
const glm::dvec3 kPip{0, 5, 0};

TEST_F(FingerPose, InfluencedConstraintPointAndItsVertexTurnByTheFullAngle) {
  const RigDeformer deformer(rig(), mesh().positions);
  const JointAngles a = angles(0, 90);
  const ControlPose pose = deformer.control_pose(a);
  const std::vector<glm::dvec3> skin = deformer.pose(a);
  int checked = 0;
  for (const int id : wrinkle("pip").influenced_points) {
    const RigPoint& p = point(id);
    if (p.kind != PointKind::Constraint) continue;
    // 90 degrees about -x: (x, y, z) - c -> (x, z, -y).
    const glm::dvec3 r = p.position - kPip;
    const glm::dvec3 expected = kPip + glm::dvec3{r.x, r.z, -r.y};
    expect_near(pose.positions[index(id)], expected);
    EXPECT_EQ(skin[*p.vertex], pose.positions[index(id)]);  // the bound vertex follows exactly
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

TEST_F(FingerPose, WrinklePointsTurnByHalfTheAngle) {
  const RigDeformer deformer(rig(), mesh().positions);
  const ControlPose pose = deformer.control_pose(angles(0, 90));
  const std::vector<glm::dvec3> skin = deformer.pose(angles(0, 90));
  for (const int id : wrinkle("pip").wrinkle_points) {
    const glm::dvec3 expected = turned(point(id).position, kPip, kFlex, 45);
    expect_near(pose.positions[index(id)], expected);
    EXPECT_EQ(skin[*point(id).vertex], pose.positions[index(id)]);
    // The Jacobian is the rotation the point received.
    const glm::dmat3 j = *pose.jacobians[index(id)];
    const glm::dmat3 r = axis_rotation(kFlex, 45);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(j[c][k], r[c][k], 1e-15);
  }
}

TEST_F(FingerPose, ChainedJointsCompose) {
  const JointAngles a = angles(30, 60);
  const ControlPose pose = pose_control_points(rig(), assign_point_motions(rig()), a);
  for (const int id : wrinkle("pip").influenced_points) {
    const glm::dvec3 local = turned(point(id).position, kPip, kFlex, 60);
    expect_near(pose.positions[index(id)], turned(local, kMcp, kFlex, 30));
  }
  for (const int id : wrinkle("pip").wrinkle_points) {
    const glm::dvec3 local = turned(point(id).position, kPip, kFlex, 30);  // half of pip's 60
    expect_near(pose.positions[index(id)], turned(local, kMcp, kFlex, 30));
  }
  for (const int id : wrinkle("mcp").wrinkle_points)
    expect_near(pose.positions[index(id)], turned(point(id).position, kMcp, kFlex, 15));
}

TEST_F(FingerPose, PointsInNoWrinkleStayAndTheRestPoseIsTheIdentity) {
  const RigDeformer deformer(rig(), mesh().positions);
  const PointMotions& motions = deformer.motions();
  const ControlPose pose = deformer.control_pose(angles(40, 70, 10));
  int still = 0;
  for (std::size_t k = 0; k < rig().points.size(); ++k)
    if (motions.motions[k].role == PointMotion::Role::Still) {
      EXPECT_EQ(pose.positions[k], rig().points[k].position);
      ++still;
    }
  EXPECT_GT(still, 0);
  EXPECT_TRUE(motions.warnings.empty()) << motions.warnings.front();
  const std::vector<glm::dvec3> rest = deformer.pose(rig().skeleton.rest_angles());
  for (std::size_t v = 0; v < rest.size(); ++v) expect_near(rest[v], mesh().positions[v], 1e-9);
}

TEST_F(FingerPose, TheDeepestJointWinsAndTheLineRoleWinsAtOneJoint) {
  Rig r = rig();
  Wrinkle& mcp = r.wrinkles[*r.wrinkle_index("mcp")];
  Wrinkle& pip = r.wrinkles[*r.wrinkle_index("pip")];
  const int line_point = pip.wrinkle_points[2];
  mcp.influenced_points.push_back(line_point);  // mcp claims it too, but pip is deeper
  pip.influenced_points.push_back(line_point);  // and at pip its line role wins
  const PointMotions motions = assign_point_motions(r);
  const PointMotion& m = motions.motions[*r.point_index(line_point)];
  EXPECT_EQ(m.role, PointMotion::Role::Line);
  EXPECT_EQ(m.joints, std::vector<int>{1});
  const ControlPose pose = pose_control_points(r, motions, angles(0, 80));
  expect_near(pose.positions[*r.point_index(line_point)], turned(point(line_point).position, kPip, kFlex, 40));
}

TEST_F(FingerPose, InflationWeightFollowsItsCurve) {
  const PointMotions motions = assign_point_motions(rig());
  const int k = index(*wrinkle("pip").inflation_point);
  const auto weight = [&](double pip) { return pose_control_points(rig(), motions, angles(0, pip)).weights[k]; };
  EXPECT_DOUBLE_EQ(weight(0), 1);
  EXPECT_DOUBLE_EQ(weight(30), 2);
  EXPECT_DOUBLE_EQ(weight(45), 2.5);
  EXPECT_DOUBLE_EQ(weight(90), 4);
  EXPECT_DOUBLE_EQ(weight(110), 4);  // constant beyond the last knot
  // Other points keep their own weights.
  EXPECT_DOUBLE_EQ(pose_control_points(rig(), motions, angles(0, 90)).weights[0], rig().points[0].weight);
}

TEST_F(FingerPose, ARaisedInflationWeightBulgesTheSkinNearItsPointAndNowhereElse) {
  const RigDeformer deformer(rig(), mesh().positions);
  const JointAngles a = angles(0, 60);
  const ControlPose inflated = deformer.control_pose(a);
  ControlPose flat = inflated;
  const int k = index(*wrinkle("pip").inflation_point);
  ASSERT_DOUBLE_EQ(inflated.weights[k], 3);
  flat.weights[k] = 1;
  const std::vector<glm::dvec3> with = deformer.deformer().deform(inflated);
  const std::vector<glm::dvec3> without = deformer.deformer().deform(flat);

  std::vector<bool> influenced(mesh().vertex_count(), false);
  for (const Influence& i : deformer.deformer().region_of_influence(k)) influenced[i.vertex] = true;
  const glm::dvec3 target = inflated.positions[k];
  double largest = 0;
  int moved = 0;
  for (std::size_t v = 0; v < with.size(); ++v) {
    const glm::dvec3 d = with[v] - without[v];
    if (!influenced[v]) {
      EXPECT_EQ(d, glm::dvec3{}) << "vertex " << v << " is outside the inflation point's region but moved";
      continue;
    }
    if (glm::length(d) == 0) continue;
    ++moved;
    largest = std::max(largest, glm::length(d));
    // Attraction: towards the inflation point, i.e. outward on the flexor side.
    EXPECT_GT(glm::dot(d, target - without[v]), 0) << "vertex " << v;
  }
  EXPECT_GT(moved, 10);
  EXPECT_GT(largest, 0.05);  // a visible bulge on a finger of radius 1
  // Far from the point (the base, below the mcp line) nothing moved at all.
  for (std::size_t v = 0; v < with.size(); ++v)
    if (mesh().positions[v].y < 1.5) {
      EXPECT_EQ(with[v], without[v]);
    }
}

/// A palm: a wrist and two sibling metacarpal joints whose wrinkles take the wrist's axis, sharing
/// an influenced point.
Rig palm_rig() {
  Rig r;
  for (int k = 0; k < 6; ++k)
    r.points.push_back({k, PointKind::Standard, {k % 2 * 1.0, 1.0 + k, k % 3 * 0.5}, 1.0, {}, {}, {}});
  r.points[0].position = {-2, 0, 0};
  r.points[1].position = {2, 0, 0};
  r.skeleton = Skeleton({{"wrist", -1, {0, 0, 0}, {{"flex", {-1, 0, 0}, -80, 80}}},
                         {"a_cmc", 0, {-1, 1, 0}, {{"flex", {-1, 0, 0}, -30, 30}}},
                         {"b_cmc", 0, {1, 1, 0}, {{"flex", {-1, 0, 0}, -30, 30}}}});
  r.wrinkles.push_back({"wrist", "wrist", {}, {0, 1}, false, std::pair{1, 0}, {}, {}, {}, {}});
  r.wrinkles.push_back({"a", "a_cmc", {}, {}, false, {}, "wrist", {2, 3}, {}, {}});
  r.wrinkles.push_back({"b", "b_cmc", {}, {}, false, {}, "wrist", {3, 4}, {}, {}});
  return r;
}

TEST(MetacarpalPose, ASharedPointTurnsByTheMeanOfTheSiblingsAngles) {
  const Rig r = palm_rig();
  const PointMotions motions = assign_point_motions(r);
  EXPECT_EQ(motions.motions[3].joints, (std::vector<int>{1, 2}));
  // Sharing between siblings is no conflict; only point 5, in no wrinkle, is warned about.
  EXPECT_THAT(motions.warnings, ::testing::ElementsAre(::testing::HasSubstr(
                                    "control point 5 is in no wrinkle, so it does not move, but it is nearer to joint b_cmc")));
  JointAngles a = r.skeleton.rest_angles();
  a[1][0] = 10;
  a[2][0] = 30;
  const ControlPose pose = pose_control_points(r, motions, a);
  const glm::dvec3 axis{-1, 0, 0};
  expect_near(pose.positions[3], turned(r.points[3].position, {0, 1, 0}, axis, 20));  // the mean
  expect_near(pose.positions[2], turned(r.points[2].position, {-1, 1, 0}, axis, 10));
  expect_near(pose.positions[4], turned(r.points[4].position, {1, 1, 0}, axis, 30));
  expect_near(pose.positions[5], r.points[5].position);  // in no wrinkle
  // On top of the wrist's turn.
  a[0][0] = 40;
  const ControlPose turned_wrist = pose_control_points(r, motions, a);
  expect_near(turned_wrist.positions[3], turned(pose.positions[3], {0, 0, 0}, axis, 40));
}

TEST(MetacarpalPose, APointClaimedByUnrelatedJointsIsWarnedAbout) {
  Rig r = palm_rig();
  r.skeleton = Skeleton({{"wrist", -1, {0, 0, 0}, {{"flex", {-1, 0, 0}, -80, 80}}},
                         {"a_cmc", 0, {-1, 1, 0}, {{"flex", {-1, 0, 0}, -30, 30}}},
                         {"b_cmc", 0, {1, 1, 0}, {{"flex", {-1, 0, 0}, -30, 30}}},
                         {"a_mcp", 1, {-1, 3, 0}, {{"flex", {-1, 0, 0}, -30, 90}}},
                         {"b_mcp", 2, {1, 3, 0}, {{"flex", {-1, 0, 0}, -30, 90}}}});
  r.wrinkles.push_back({"am", "a_mcp", {}, {}, false, {}, "wrist", {5}, {}, {}});
  r.wrinkles.push_back({"bm", "b_mcp", {}, {}, false, {}, "wrist", {5}, {}, {}});
  const PointMotions motions = assign_point_motions(r);
  ASSERT_EQ(motions.warnings.size(), 1u);
  EXPECT_THAT(motions.warnings[0], ::testing::HasSubstr("control point 5 is claimed by unrelated joints a_mcp, b_mcp"));
  EXPECT_EQ(motions.motions[5].joints, std::vector<int>{3});
}

}  // namespace
}  // namespace handrig
