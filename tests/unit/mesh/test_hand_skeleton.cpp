// The default skeleton that make_hand() places in its skin: DESIGN.md's joint and DOF names in
// a parents-first tree, centres inside the skin at anatomical depths, unit axes across the digits
// whose positive direction curls towards the palm, and realistic limits.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "default_hand.h"
#include "hand_measures.h"
#include "mesh/hand_generator.h"
#include "mesh/mesh_queries.h"

namespace handrig {
namespace {

using testing::default_hand;
using testing::joints_by_name;

const std::vector<std::string> kFingers{"index", "middle", "ring", "pinky"};

/// The digit a joint belongs to: "index" for index_pip, "" for the wrist.
std::string digit_of(const std::string& joint) {
  const auto underscore = joint.find('_');
  return underscore == std::string::npos ? "" : joint.substr(0, underscore);
}

std::string last_joint(const std::string& digit) { return digit == "thumb" ? "thumb_ip" : digit + "_dip"; }

/// A point at the tip of each digit: 2 cm beyond its last joint along its last bone (the
/// fingertips' pads are 1.5-2.5 cm beyond the dip joints).
std::map<std::string, glm::dvec3> fingertips(const std::vector<HandJoint>& skeleton) {
  std::map<std::string, HandJoint> joints;
  for (const HandJoint& j : skeleton) joints[j.name] = j;
  std::map<std::string, glm::dvec3> tips;
  for (const std::string digit : {"thumb", "index", "middle", "ring", "pinky"}) {
    const HandJoint& last = joints.at(last_joint(digit));
    const glm::dvec3 bone = last.center - joints.at(last.parent).center;
    tips[digit] = last.center + bone * (2 / glm::length(bone));
  }
  return tips;
}

TEST(HandSkeleton, HasTheDefaultJointsParentsFirst) {
  const auto joints = default_hand_joints();
  std::map<std::string, std::pair<std::string, std::vector<std::string>>> expected{
      {"wrist", {"", {"flex", "deviation"}}},
      {"thumb_cmc", {"wrist", {"flex", "abduct"}}},
      {"thumb_mcp", {"thumb_cmc", {"flex"}}},
      {"thumb_ip", {"thumb_mcp", {"flex"}}}};
  for (const auto& f : kFingers) {
    expected[f + "_cmc"] = {"wrist", {"flex"}};
    expected[f + "_mcp"] = {f + "_cmc", {"flex", "abduct"}};
    expected[f + "_pip"] = {f + "_mcp", {"flex"}};
    expected[f + "_dip"] = {f + "_pip", {"flex"}};
  }
  ASSERT_EQ(joints.size(), expected.size());
  std::set<std::string> seen;
  for (const HandJoint& j : joints) {
    ASSERT_TRUE(expected.count(j.name)) << j.name;
    EXPECT_TRUE(seen.insert(j.name).second) << j.name << " twice";
    EXPECT_EQ(j.parent, expected[j.name].first) << j.name;
    if (!j.parent.empty()) {
      EXPECT_TRUE(seen.count(j.parent)) << j.name << " comes before its parent";
    }
    std::vector<std::string> dofs;
    for (const HandDof& d : j.dofs) {
      dofs.push_back(d.name);
      EXPECT_NEAR(glm::length(d.axis), 1, 1e-12) << j.name << "." << d.name;
      EXPECT_LT(d.min_deg, d.max_deg) << j.name << "." << d.name;
    }
    EXPECT_EQ(dofs, expected[j.name].second) << j.name;
  }
  EXPECT_EQ(joints.front().name, "wrist");
}

TEST(HandSkeleton, HasRealisticLimits) {
  std::map<std::string, HandJoint> joints;
  for (const HandJoint& j : default_hand_joints()) joints[j.name] = j;
  const auto limits = [&](const std::string& joint, std::size_t dof) {
    const HandDof& d = joints.at(joint).dofs.at(dof);
    return std::pair{d.min_deg, d.max_deg};
  };
  EXPECT_EQ(limits("wrist", 0), std::pair(-70.0, 80.0));
  EXPECT_EQ(limits("wrist", 1), std::pair(-20.0, 30.0));
  double previous_cmc = 0;
  for (const auto& f : kFingers) {
    EXPECT_EQ(limits(f + "_mcp", 0), std::pair(-20.0, 90.0));
    EXPECT_EQ(limits(f + "_mcp", 1), std::pair(-20.0, 20.0));
    EXPECT_EQ(limits(f + "_pip", 0), std::pair(0.0, 110.0));
    EXPECT_EQ(limits(f + "_dip", 0), std::pair(-10.0, 80.0));
    // The palm's arch: the metacarpals move more towards the little finger, 5..20 degrees.
    const auto [lo, hi] = limits(f + "_cmc", 0);
    EXPECT_EQ(lo, 0);
    EXPECT_GE(hi, 5);
    EXPECT_LE(hi, 20);
    EXPECT_GT(hi, previous_cmc);
    previous_cmc = hi;
  }
  EXPECT_EQ(limits("thumb_cmc", 0), std::pair(-20.0, 50.0));
  EXPECT_EQ(limits("thumb_cmc", 1), std::pair(0.0, 60.0));
  EXPECT_EQ(limits("thumb_mcp", 0), std::pair(-10.0, 60.0));
  EXPECT_EQ(limits("thumb_ip", 0), std::pair(-15.0, 80.0));
}

TEST(HandSkeleton, JointsSitInsideTheSkinDigitJointsAt45PercentDepth) {
  // make_hand() generates the skin, once for this test (several seconds).
  const MeshInsideTest inside(default_hand().mesh);
  for (const HandJoint& j : default_hand().joints) EXPECT_TRUE(inside.contains(j.center)) << j.name;
  // Along the palm-side direction across the bone (flex axis x bone), the skin is at distance
  // `palmar` on the palm side and `dorsal` on the back; the joint sits at palmar / (sum).
  const Mesh& mesh = default_hand().mesh;
  const auto joints = joints_by_name(default_hand());
  std::vector<std::string> names{"thumb_mcp", "thumb_ip"};
  for (const auto& f : kFingers)
    for (const char* j : {"_mcp", "_pip", "_dip"}) names.push_back(f + j);
  for (const auto& name : names) {
    const HandJoint& j = joints.at(name);
    const HandJoint& parent = joints.at(j.parent);
    const glm::dvec3 bone = glm::normalize(j.center - parent.center);
    glm::dvec3 palm_side = glm::cross(j.dofs[0].axis, bone);
    palm_side = glm::normalize(palm_side);
    const auto palmar = testing::ray_hit(mesh, j.center, palm_side);
    const auto dorsal = testing::ray_hit(mesh, j.center, -palm_side);
    ASSERT_TRUE(palmar && dorsal) << name;
    const double depth = *palmar / (*palmar + *dorsal);
    EXPECT_GT(depth, 0.35) << name;
    EXPECT_LT(depth, 0.55) << name;
  }
}

TEST(HandSkeleton, FlexAxesRunAcrossTheirBones) {
  const auto skeleton = default_hand_joints();
  const auto tips = fingertips(skeleton);
  for (const HandJoint& j : skeleton) {
    const std::string digit = digit_of(j.name);
    if (digit.empty()) continue;
    // The bone the joint moves: to the next joint of the chain, or to the tip.
    glm::dvec3 distal = tips.at(digit);
    for (const HandJoint& child : skeleton)
      if (child.parent == j.name) distal = child.center;
    const glm::dvec3 bone = glm::normalize(distal - j.center);
    EXPECT_LT(std::abs(glm::dot(j.dofs[0].axis, bone)), std::sin(20 * 3.14159265358979323846 / 180)) << j.name;
    if (j.dofs.size() > 1) {
      EXPECT_LT(std::abs(glm::dot(j.dofs[0].axis, j.dofs[1].axis)), 0.2) << j.name;
    }
  }
}

TEST(HandSkeleton, PositiveFlexCurlsTheTipTowardsThePalm) {
  const auto skeleton = default_hand_joints();
  const auto tips = fingertips(skeleton);
  for (const HandJoint& j : skeleton) {
    const std::string digit = digit_of(j.name);
    const glm::dvec3 tip = tips.at(digit.empty() ? "middle" : digit);
    const glm::dvec3 turned = testing::rotate_about(tip, j.center, j.dofs[0].axis, 30);
    EXPECT_LT(turned.z, tip.z - 0.1) << j.name;
  }
}

TEST(HandSkeleton, PositiveAbductionSpreadsAwayFromTheMiddleFinger) {
  const auto skeleton = default_hand_joints();
  std::map<std::string, HandJoint> joints;
  for (const HandJoint& j : skeleton) joints[j.name] = j;
  const auto tips = fingertips(skeleton);
  const auto moved = [&](const std::string& joint, const std::string& digit) {
    const HandJoint& j = joints.at(joint);
    return testing::rotate_about(tips.at(digit), j.center, j.dofs[1].axis, 15) - tips.at(digit);
  };
  EXPECT_LT(moved("index_mcp", "index").x, -0.3);
  EXPECT_LT(moved("middle_mcp", "middle").x, -0.3);  // the middle finger's own abduction: radial
  EXPECT_GT(moved("ring_mcp", "ring").x, 0.3);
  EXPECT_GT(moved("pinky_mcp", "pinky").x, 0.3);
  // The thumb leaves the palm and the index: forwards (-z) and outwards (-x).
  const glm::dvec3 thumb = moved("thumb_cmc", "thumb");
  EXPECT_LT(thumb.z, -0.3);
  EXPECT_LT(thumb.x, -0.3);
  // Wrist deviation: positive is ulnar, the hand turning towards the little finger.
  EXPECT_GT(moved("wrist", "middle").x, 1.0);
}

}  // namespace
}  // namespace handrig
