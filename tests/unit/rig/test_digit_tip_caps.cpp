// The caps of points beyond a digit's tip (src/rig/digit_tip_caps.h) and the feature sizes they and
// the auto-rig's spacing come from (src/rig/bone_feature_size.h), on a capsule finger whose
// numbers are known by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/mesh_queries.h"
#include "mesh/primitives.h"
#include "rig/bone_feature_size.h"
#include "rig/autorig.h"
#include "rig/bone_layout.h"
#include "rig/digit_tip_caps.h"
#include "support/hand_family.h"

namespace handrig {
namespace {

/// A two-joint finger along +y: `base` at the origin, `end` at (0, 3, 0), its bone running to the
/// capsule's tip.
Skeleton finger_skeleton() {
  const Dof flex{"flex", {1, 0, 0}, -90, 90};
  return Skeleton({{"base", -1, {0, 0, 0}, {flex}}, {"end", 0, {0, 3, 0}, {flex}}});
}

TEST(BoneFeatureSize, IsTheMedianDistanceFromTheBoneAndTheMeanEdgeOfItsTriangles) {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {3, 0, 0}, {3, 4, 0}, {9, 9, 9}};
  mesh.triangles = {{0, 1, 2}, {1, 2, 3}};
  BoneLayout bones;
  bones.tips = {{0, 1, 0}, {0, 2, 0}, {0, 3, 0}};
  bones.owner = {0, 0, 0, 1};
  bones.owner_distance = {1, 3, 2, 5};
  const std::vector<BoneFeatureSize> f = bone_feature_sizes(mesh, bones, 0.25);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_DOUBLE_EQ(f[0].radius, 2);  // the median of 1, 3, 2
  EXPECT_DOUBLE_EQ(f[0].edge, 4);    // (3 + 4 + 5) / 3: the one triangle all of whose corners it owns
  EXPECT_DOUBLE_EQ(f[1].radius, 5);
  EXPECT_DOUBLE_EQ(f[1].edge, 0.25);  // owns no whole triangle
  EXPECT_DOUBLE_EQ(f[2].radius, 0.25);
  EXPECT_DOUBLE_EQ(f[2].edge, 0.25);
}

TEST(BoneFeatureSize, OfACapsuleIsItsRadiusAndHalvesItsEdgeWhenTwiceAsFine) {
  const Skeleton skeleton = finger_skeleton();
  const Mesh coarse = make_capsule(1, 6, 4, 6, 12), fine = make_capsule(1, 6, 8, 12, 24);
  const std::vector<BoneFeatureSize> a = bone_feature_sizes(coarse, bone_layout(coarse.positions, skeleton), 0);
  const std::vector<BoneFeatureSize> b = bone_feature_sizes(fine, bone_layout(fine.positions, skeleton), 0);
  // The base's skin is the cylinder round its bone; the end's bone runs on to the tip, past the
  // centre of the cap, whose vertices stand nearer it (cos of their latitude).
  EXPECT_NEAR(a[0].radius, 1, 1e-9);
  EXPECT_NEAR(b[0].radius, 1, 1e-9);
  EXPECT_GT(a[1].radius, std::cos(std::acos(-1.0) / 8) - 1e-9);
  EXPECT_LE(a[1].radius, 1 + 1e-9);
  EXPECT_GE(b[1].radius, a[1].radius);
  for (int j = 0; j < 2; ++j) EXPECT_NEAR(a[j].edge / b[j].edge, 2, 0.2);
}

TEST(DigitTipCaps, CapTheTipOutsideTheSkinWithItsLastJoint) {
  const Skeleton skeleton = finger_skeleton();
  const Mesh mesh = make_capsule(1, 6, 4, 6, 12);
  const BoneLayout bones = bone_layout(mesh.positions, skeleton);
  ASSERT_NEAR(bones.tips[1].y, 7, 1e-9);
  const std::vector<double> radii{1, 1};
  const std::vector<TipCapPoint> cap = digit_tip_caps(mesh, skeleton, bones, radii, 0.3, 0.8);
  // The pole, round(2 pi 1.3 sin 35 / 0.8) = 6 and round(2 pi 1.3 sin 70 / 0.8) = 10 around.
  ASSERT_EQ(cap.size(), 17u);
  const MeshInsideTest inside(mesh);
  int pole = 0;
  for (const TipCapPoint& p : cap) {
    EXPECT_EQ(p.joint, 1);
    EXPECT_FALSE(inside.contains(p.position));
    // On the tip's sphere (centre (0, 6, 0), radius 1) grown by the offset, 70 degrees from the bone at most.
    EXPECT_NEAR(glm::distance(p.position, glm::dvec3{0, 6, 0}), 1.3, 1e-9);
    EXPECT_GE(p.position.y, 6 + 1.3 * std::cos(70 * std::acos(-1.0) / 180) - 1e-9);
    if (glm::distance(p.position, glm::dvec3{0, 7.3, 0}) < 1e-9) ++pole;
  }
  EXPECT_EQ(pole, 1);
}

TEST(DigitTipCaps, LeaveOutPointsNearerAnotherBonesSkin) {
  const Skeleton skeleton = finger_skeleton();
  Mesh mesh = make_capsule(1, 6, 4, 6, 12);
  BoneLayout bones = bone_layout(mesh.positions, skeleton);
  // A ball of the base's skin beside the tip (a palm under a curled tip).
  const Mesh ball = make_uv_sphere(0.5, 6, 12);
  const int first = static_cast<int>(mesh.positions.size());
  for (const glm::dvec3& p : ball.positions) {
    mesh.positions.push_back(p + glm::dvec3{1.8, 6.5, 0});
    bones.owner.push_back(0);
    bones.owner_distance.push_back(0.5);
  }
  for (const auto& t : ball.triangles) mesh.triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
  const std::vector<double> radii{1, 1};
  const std::vector<TipCapPoint> cap = digit_tip_caps(mesh, skeleton, bones, radii, 0.3, 0.8);
  EXPECT_GT(cap.size(), 10u);
  EXPECT_LT(cap.size(), 17u);
  for (const TipCapPoint& p : cap) {
    double nearest = INFINITY;
    int owner = -1;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
      if (const double d = glm::distance(p.position, mesh.positions[v]); d < nearest) nearest = d, owner = bones.owner[v];
    EXPECT_EQ(owner, 1) << "a cap point nearer the ball than the tip, at y " << p.position.y;
  }
}

// With AutorigOptions::tip_caps on, the auto-rig adds each cap to its last joint's wrinkle.
TEST(DigitTipCaps, GoToTheLastJointsWrinklesInTheAutoRig) {
  const testing::FamilyHand& h = testing::metre_hand_down_y(HANDRIG_SOURCE_DIR);
  AutorigOptions options;
  options.tips = h.tips;
  options.repair_rounds = 0;
  const Rig plain = autorig(h.mesh, h.truth, "family.glb", options);
  options.tip_caps = true;
  const Rig capped = autorig(h.mesh, h.truth, "family.glb", options);
  EXPECT_GT(capped.points.size(), plain.points.size());
  int more = 0;
  for (std::size_t w = 0; w < plain.wrinkles.size(); ++w) {
    const std::string& name = plain.wrinkles[w].name;
    const bool last = name.ends_with("_dip") || name == "thumb_ip";
    if (last && capped.wrinkles[w].influenced_points.size() > plain.wrinkles[w].influenced_points.size()) ++more;
  }
  EXPECT_EQ(more, 5);
}

}  // namespace
}  // namespace handrig
