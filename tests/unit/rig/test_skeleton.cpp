// Skeleton and forward kinematics (src/rig/skeleton.h, rigid.h): the right-hand rule, the DOF
// order R = R(ax0, a0) R(ax1, a1), chains composing, limits clamping.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dffd/error.h"
#include "rig/posing.h"
#include "rig/skeleton.h"
#include "support/vec3_expect.h"

namespace handrig {
namespace {

using testing::expect_near;

Joint joint(const std::string& name, int parent, glm::dvec3 center, std::vector<Dof> dofs) {
  return {name, parent, center, std::move(dofs)};
}

TEST(Rigid, RightHandRule) {
  // Counter-clockwise seen from the axis's tip: about +z, +x turns to +y; about +x, +y to +z.
  expect_near(axis_rotation({0, 0, 1}, 90) * glm::dvec3{1, 0, 0}, {0, 1, 0});
  expect_near(axis_rotation({1, 0, 0}, 90) * glm::dvec3{0, 1, 0}, {0, 0, 1});
  expect_near(axis_rotation({0, 1, 0}, 90) * glm::dvec3{0, 0, 1}, {1, 0, 0});
  // About -x (a finger's flex axis), +y (along the finger) turns to -z (the palm).
  expect_near(axis_rotation({-1, 0, 0}, 90) * glm::dvec3{0, 1, 0}, {0, 0, -1});
}

TEST(Rigid, RotationIsOrthonormalForAnyAxis) {
  const glm::dvec3 axis = glm::normalize(glm::dvec3{0.3, -0.5, 0.8});
  const glm::dmat3 r = axis_rotation(axis, 37.5);
  const glm::dmat3 product = r * glm::transpose(r);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(product[j][i], i == j ? 1.0 : 0.0, 1e-15);
  expect_near(r * axis, axis, 1e-15);
}

TEST(ForwardKinematics, TurnsAboutTheJointCentre) {
  const Skeleton s({joint("a", -1, {1, 2, 3}, {{"flex", {-1, 0, 0}, -90, 90}})});
  JointAngles angles = s.rest_angles();
  angles[0][0] = 90;
  const Rigid t = forward_kinematics(s, angles)[0];
  expect_near(t({1, 2, 3}), {1, 2, 3});
  expect_near(t({1, 4, 3}), {1, 2, 1});  // 2 along +y turns to 2 along -z
}

TEST(ForwardKinematics, SecondDofIsAppliedFirst) {
  const Skeleton s({joint("a", -1, {0, 0, 0}, {{"first", {0, 0, 1}, -180, 180}, {"second", {1, 0, 0}, -180, 180}})});
  JointAngles angles = s.rest_angles();
  angles[0] = {90, 90};
  const Rigid t = forward_kinematics(s, angles)[0];
  // R(z, 90) R(x, 90) y: x first turns y to z, which z leaves alone.
  expect_near(t({0, 1, 0}), {0, 0, 1});
  // The other order would give R(x, 90) R(z, 90) y = R(x, 90) (-x) = -x.
  expect_near(axis_rotation({1, 0, 0}, 90) * (axis_rotation({0, 0, 1}, 90) * glm::dvec3{0, 1, 0}), {-1, 0, 0});
}

TEST(ForwardKinematics, ChainsCompose) {
  // A finger along +y: base at 0, middle at 3, tip point at 5.
  const Skeleton s({joint("base", -1, {0, 0, 0}, {{"flex", {-1, 0, 0}, -180, 180}}),
                    joint("mid", 0, {0, 3, 0}, {{"flex", {-1, 0, 0}, -180, 180}})});
  JointAngles angles = s.rest_angles();
  angles[0][0] = 90;
  angles[1][0] = 90;
  const std::vector<Rigid> t = forward_kinematics(s, angles);
  // The middle joint goes to (0, 0, -3); the tip, 2 beyond it, turns twice: pointing -y.
  expect_near(t[1]({0, 3, 0}), {0, 0, -3});
  expect_near(t[1]({0, 5, 0}), {0, -2, -3});
  expect_near(t[0]({0, 5, 0}), {0, 0, -5});  // the parent alone moves it rigidly
  // T_mid = T_base o Rot(c_mid; R_mid), checked against an independent composition.
  const glm::dvec3 local = glm::dvec3{0, 3, 0} + axis_rotation({-1, 0, 0}, 90) * (glm::dvec3{0.5, 4, 0.25} - glm::dvec3{0, 3, 0});
  expect_near(t[1]({0.5, 4, 0.25}), axis_rotation({-1, 0, 0}, 90) * local);
}

TEST(ForwardKinematics, ChildrenMayComeBeforeParentsInTheList) {
  const Skeleton s({joint("mid", 1, {0, 3, 0}, {{"flex", {-1, 0, 0}, -180, 180}}),
                    joint("base", -1, {0, 0, 0}, {{"flex", {-1, 0, 0}, -180, 180}})});
  EXPECT_EQ(s.order(), (std::vector<int>{1, 0}));
  EXPECT_EQ(s.depth(0), 1);
  JointAngles angles = s.rest_angles();
  angles[1][0] = 90;
  expect_near(forward_kinematics(s, angles)[0]({0, 3, 0}), {0, 0, -3});
}

TEST(Skeleton, RejectsCyclesAndBadJoints) {
  EXPECT_THROW(Skeleton({joint("a", 1, {}, {{"f", {1, 0, 0}, 0, 1}}), joint("b", 0, {}, {{"f", {1, 0, 0}, 0, 1}})}), InputError);
  EXPECT_THROW(Skeleton({joint("a", -1, {}, {})}), InputError);
  EXPECT_THROW(Skeleton({joint("a", -1, {}, {{"f", {2, 0, 0}, 0, 1}})}), InputError);
  EXPECT_THROW(Skeleton({joint("a", -1, {}, {{"f", {1, 0, 0}, 0, 1}}), joint("a", 0, {}, {{"f", {1, 0, 0}, 0, 1}})}), InputError);
}

TEST(ResolvePose, ClampsToTheLimitsAndSaysWhich) {
  const Skeleton s({joint("pip", -1, {0, 0, 0}, {{"flex", {-1, 0, 0}, 0, 110}}),
                    joint("mcp", 0, {0, 0, 0}, {{"flex", {-1, 0, 0}, -20, 90}, {"abduct", {0, 0, 1}, -20, 20}})});
  const ResolvedPose r = resolve_pose(s, {{"pip", {{"flex", 130}}}, {"mcp", {{"abduct", -25}, {"flex", 45}}}}, "p");
  EXPECT_EQ(r.angles[0][0], 110);
  EXPECT_EQ(r.angles[1][0], 45);
  EXPECT_EQ(r.angles[1][1], -20);
  EXPECT_THAT(r.clamped, ::testing::UnorderedElementsAre("pip.flex: 130 clamped to 110", "mcp.abduct: -25 clamped to -20"));
  EXPECT_THROW(resolve_pose(s, {{"dip", {{"flex", 1}}}}, "p"), InputError);
  EXPECT_THROW(resolve_pose(s, {{"pip", {{"twist", 1}}}}, "p"), InputError);
}

}  // namespace
}  // namespace handrig
