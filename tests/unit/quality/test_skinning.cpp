// The baselines (skinning.h): DQS reproduces a rigid motion exactly whatever the weights, equals
// LBS where a vertex follows one joint, and keeps the distance to a bend's centre where LBS
// shrinks it (the candy-wrapper effect), against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "dffd/error.h"
#include "quality/skinning.h"
#include "rig/rigid.h"

namespace handrig::quality {
namespace {

constexpr double kTol = 1e-12;

/// Three joints and a fixed set of positions spread around them.
std::vector<glm::dvec3> points() {
  std::vector<glm::dvec3> p;
  for (int i = 0; i < 20; ++i) p.push_back({std::sin(1.3 * i) * 2, 0.4 * i - 3, std::cos(0.7 * i) * 1.5});
  return p;
}

/// Mixed weights over joints 0, 1, 2 and the still forearm (-1), different per vertex.
VertexWeights mixed(std::size_t n, bool with_still) {
  VertexWeights w(n);
  for (std::size_t v = 0; v < n; ++v) {
    const double a = 0.1 + 0.8 * std::fmod(0.37 * v, 1.0), b = (1 - a) * 0.6;
    w[v] = {{0, a}, {1, b}, {with_still ? -1 : 2, 1 - a - b}};
  }
  return w;
}

TEST(Skinning, DqsReproducesOneRigidMotionSharedByEveryJointExactly) {
  const Rigid motion = rotation_about({0.3, -1, 2}, axis_rotation(glm::normalize(glm::dvec3(1, 2, -0.5)), 73)) *
                       Rigid{glm::dmat3(1.0), {0.5, -2, 1}};
  const std::vector<Rigid> world(3, motion);
  const std::vector<glm::dvec3> rest = points();
  const std::vector<glm::dvec3> dqs = dual_quaternion_blend(rest, mixed(rest.size(), false), world);
  const std::vector<glm::dvec3> lbs = linear_blend(rest, mixed(rest.size(), false), world);
  for (std::size_t v = 0; v < rest.size(); ++v) {
    EXPECT_NEAR(glm::distance(dqs[v], motion(rest[v])), 0, kTol) << v;
    EXPECT_NEAR(glm::distance(lbs[v], motion(rest[v])), 0, kTol) << v;
  }
}

TEST(Skinning, DqsEqualsLbsForSingleJointWeights) {
  const std::vector<Rigid> world = {rotation_about({0, 1, 0}, axis_rotation({1, 0, 0}, 90)),
                                    rotation_about({0, 3, 0}, axis_rotation({0, 0, 1}, -170)) * Rigid{glm::dmat3(1.0), {1, 2, 3}},
                                    Rigid{axis_rotation(glm::normalize(glm::dvec3(1, 1, 1)), 179.9), {-4, 0, 2}}};
  const std::vector<glm::dvec3> rest = points();
  VertexWeights single(rest.size());
  for (std::size_t v = 0; v < rest.size(); ++v) single[v] = {{static_cast<int>(v % 4) - 1, 1.0}};  // -1 (still), 0, 1, 2
  const std::vector<glm::dvec3> dqs = dual_quaternion_blend(rest, single, world), lbs = linear_blend(rest, single, world);
  for (std::size_t v = 0; v < rest.size(); ++v) {
    const int j = single[v][0].joint;
    EXPECT_NEAR(glm::distance(lbs[v], j < 0 ? rest[v] : world[j](rest[v])), 0, kTol) << v;
    EXPECT_NEAR(glm::distance(dqs[v], lbs[v]), 0, 1e-11) << v;
  }
}

TEST(Skinning, HalfAndHalfAcrossA90DegreeBendTurnsBy45ForDqsAndShrinksForLbs) {
  // Joint 0 still, joint 1 turned 90 degrees about z through the origin; a vertex at (2, 0, 0)
  // weighted half to each. DQS: turned by 45 degrees, (sqrt 2, sqrt 2, 0). LBS: the midpoint of
  // (2, 0, 0) and (0, 2, 0), (1, 1, 0), at distance sqrt 2 instead of 2.
  const std::vector<Rigid> world = {Rigid{}, rotation_about({0, 0, 0}, axis_rotation({0, 0, 1}, 90))};
  const std::vector<glm::dvec3> rest = {{2, 0, 0}};
  const VertexWeights half = {{{0, 0.5}, {1, 0.5}}};
  const glm::dvec3 dqs = dual_quaternion_blend(rest, half, world)[0], lbs = linear_blend(rest, half, world)[0];
  EXPECT_NEAR(glm::distance(dqs, glm::dvec3(std::sqrt(2.0), std::sqrt(2.0), 0)), 0, kTol);
  EXPECT_NEAR(glm::distance(lbs, glm::dvec3(1, 1, 0)), 0, kTol);
}

TEST(Skinning, DqsBlendsTheShorterWayRoundWhenAQuaternionHasTheOtherSign) {
  // A turn by 350 degrees is a turn by -10: blended half with a still joint it gives -5 degrees,
  // not 175 (quat_cast may give either sign; the blend takes the first influence's hemisphere).
  const std::vector<Rigid> world = {Rigid{}, rotation_about({0, 0, 0}, axis_rotation({0, 0, 1}, 350))};
  const std::vector<glm::dvec3> rest = {{1, 0, 0}};
  const glm::dvec3 dqs = dual_quaternion_blend(rest, {{{0, 0.5}, {1, 0.5}}}, world)[0];
  const double a = glm::radians(-5.0);
  EXPECT_NEAR(glm::distance(dqs, glm::dvec3(std::cos(a), std::sin(a), 0)), 0, kTol);
}

TEST(SkinWeights, NamedWeightsNormaliseAndSendUnknownJointsToTheStillForearm) {
  const std::vector<Dof> flex = {Dof{"flex", {1, 0, 0}, -90, 90}};
  const Skeleton s({Joint{"wrist", -1, {0, 0, 0}, flex}, Joint{"index_mcp", 0, {0, 1, 0}, flex}});
  const VertexWeights w = named_weights({{{"index_mcp", 3.0}, {"", 1.0}}, {{"wrist", 2.0}, {"index_mcp", 0.0}}}, s, 2, "hand.glb");
  ASSERT_EQ(w[0].size(), 2u);
  EXPECT_EQ(w[0][0].joint, 1);
  EXPECT_DOUBLE_EQ(w[0][0].weight, 0.75);
  EXPECT_EQ(w[0][1].joint, -1);
  EXPECT_DOUBLE_EQ(w[0][1].weight, 0.25);
  ASSERT_EQ(w[1].size(), 1u);  // the zero weight is dropped
  EXPECT_EQ(w[1][0].joint, 0);
  EXPECT_DOUBLE_EQ(w[1][0].weight, 1.0);
  EXPECT_THROW(named_weights({{}}, s, 2, "hand.glb"), InputError);
}

}  // namespace
}  // namespace handrig::quality
