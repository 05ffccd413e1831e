// The default fit without any skeleton (fit_hand_skeleton) on hands of the family whose shape is
// not the bundled hand's moved (tests/support/hand_family.h): other phalanx proportions, short
// fingers, curled fingers, fingers spread, a thumb tucked (CMC 20 and 30 degrees), a flatter and a
// rounder thumb, and a big mesh;
// the plain member too.
// Fitted joints within 4% of the hand's length of the true ones and flex axes within 15 degrees; rigged and posed (index PIP 90, middle MCP 90, a fist)
// with no non-finite vertex and every seam closed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <numbers>
#include <tuple>

#include "dffd/error.h"
#include "mesh/primitives.h"
#include "mesh/vertex_weld.h"
#include "rig/autorig.h"
#include "rig/default_skeleton_fit.h"
#include "rig/digit_profile.h"
#include "rig/knuckle_frame.h"
#include "support/hand_family.h"

namespace handrig {
namespace {

using testing::FamilyHand;

// Fingers along -Y in metres (turned 180 degrees about z), as the third-party hand.
const std::array<double, 9> kDownY = {-0.01, 0, 0, 0, -0.01, 0, 0, 0, 0.01};
// Metres, turned 90 degrees about two axes.
const std::array<double, 9> kRotated = {0, 0, 0.01, 0.01, 0, 0, 0, 0.01, 0};

double angle_deg(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180 / std::numbers::pi;
}

/// The worst joint (share of the hand's length) and flex axis (degrees) of `got` against the truth.
struct Worst {
  double joint = 0, axis = 0;
  std::string joint_name, axis_name;
};
Worst worst_errors(const Skeleton& got, const FamilyHand& hand) {
  Worst w;
  for (const Joint& truth : hand.truth.joints()) {
    const Joint& joint = got.joint(*got.find(truth.name));
    if (const double e = glm::distance(joint.center, truth.center) / hand.length; e > w.joint) w.joint = e, w.joint_name = truth.name;
    if (const double e = angle_deg(joint.dofs[0].axis, truth.dofs[0].axis); e > w.axis) w.axis = e, w.axis_name = truth.name;
  }
  return w;
}

/// How far `got`'s joint `name` is from the true one, share of the hand's length.
double joint_error(const Skeleton& got, const FamilyHand& hand, const std::string& name) {
  return glm::distance(got.joint(*got.find(name)).center, hand.truth.joint(*hand.truth.find(name)).center) / hand.length;
}

void expect_close_skeleton(const Skeleton& got, const FamilyHand& hand) {
  ASSERT_EQ(got.size(), hand.truth.size());
  for (const Joint& truth : hand.truth.joints()) {
    const std::optional<int> j = got.find(truth.name);
    ASSERT_TRUE(j) << truth.name;
    EXPECT_LE(glm::distance(got.joint(*j).center, truth.center), 0.04 * hand.length)
        << hand.name << ": " << truth.name << " is " << 100 * glm::distance(got.joint(*j).center, truth.center) / hand.length
        << "% of the hand's length away";
    EXPECT_LE(angle_deg(got.joint(*j).dofs[0].axis, truth.dofs[0].axis), 15.0) << hand.name << ": " << truth.name << "'s flex axis";
  }
  const Worst w = worst_errors(got, hand);
  std::printf("%s (default fit): worst joint %.1f%% of the hand's length (%s), worst flex axis %.1f deg (%s)\n", hand.name.c_str(),
              100 * w.joint, w.joint_name.c_str(), w.axis, w.axis_name.c_str());
}

/// Prints the errors of the joints the fit finds hardest (thumb CMC and MCP, the little finger's
/// three), share of the hand's length.
void print_watched_joints(const Skeleton& got, const FamilyHand& hand) {
  std::printf("%s:", hand.name.c_str());
  for (const char* name : {"thumb_cmc", "thumb_mcp", "pinky_mcp", "pinky_pip", "pinky_dip"})
    std::printf(" %s %.2f%%", name, 100 * joint_error(got, hand, name));
  std::printf(" of the hand's length\n");
}

/// Poses the rig over the hand's vertices: no non-finite vertex, every seam copy equal to its
/// first copy to the bit.
void expect_poses(const Rig& rig, const Mesh& mesh, const std::string& what) {
  ASSERT_GT(weld_equal_positions(mesh.positions).copies(), 0u);
  for (const testing::PoseCheck& c : testing::check_poses(rig, mesh)) {
    EXPECT_EQ(c.non_finite, 0u) << what << ", " << c.name << ": non-finite vertices";
    EXPECT_EQ(c.seams_open, 0u) << what << ", " << c.name << ": seam copies apart";
  }
}

struct FitCase {
  std::string name;
  FamilyHand (*make)();
  /// What this member's fit measured (worst joint, share of the hand's length; worst flex axis,
  /// degrees) with a little room: a regression bound within the 4% and 15 degrees.
  double joint_bound = 0.04, axis_bound = 15;
};

FamilyHand plain() {
  return testing::transformed(testing::bundled_family_hand(HANDRIG_SOURCE_DIR, 1200), kDownY, {0.01, -0.02, 0.03}, "plain");
}
FamilyHand proportioned() {
  return testing::transformed(testing::proportioned_family_hand(HANDRIG_SOURCE_DIR, 1200, 1.25, 0.8), kDownY, {0.01, -0.02, 0.03},
                              "proportioned");
}
FamilyHand short_fingers() {
  return testing::transformed(testing::proportioned_family_hand(HANDRIG_SOURCE_DIR, 1200, 0.8, 0.8), kRotated, {0.01, -0.02, 0.03},
                              "short_fingers");
}
FamilyHand spread_fingers() {
  return testing::transformed(testing::posed_family_hand(HANDRIG_SOURCE_DIR, 1200, testing::spread_fingers_pose(), "spread_fingers"),
                              kDownY, {0.01, -0.02, 0.03}, "spread_fingers");
}
FamilyHand curled() {
  return testing::transformed(testing::posed_family_hand(HANDRIG_SOURCE_DIR, 1200, testing::curled_fingers_pose(), "curled"), kRotated,
                              {0.01, -0.02, 0.03}, "curled");
}
FamilyHand tucked_thumb() {
  return testing::transformed(testing::posed_family_hand(HANDRIG_SOURCE_DIR, 1200, testing::tucked_thumb_pose(), "tucked_thumb"), kDownY,
                              {0.01, -0.02, 0.03}, "tucked_thumb");
}

FamilyHand tucked_thumb_30() {
  return testing::transformed(
      testing::posed_family_hand(HANDRIG_SOURCE_DIR, 1200, {{"thumb_cmc", {30, 0}}, {"thumb_mcp", {15, 0}}}, "tucked_thumb_30"), kDownY,
      {0.01, -0.02, 0.03}, "tucked_thumb_30");
}

class DefaultFitFamily : public ::testing::TestWithParam<FitCase> {};

TEST_P(DefaultFitFamily, FindsTheJointsAndRigsAndPoses) {
  const FamilyHand h = GetParam().make();
  const FittedSkeleton fitted = fit_hand_skeleton(h.mesh, h.name + ".obj");
  EXPECT_FALSE(fitted.left);
  for (const std::string& note : fitted.notes) std::printf("%s: %s\n", h.name.c_str(), note.c_str());
  expect_close_skeleton(fitted.skeleton, h);
  const Worst w = worst_errors(fitted.skeleton, h);
  EXPECT_LE(w.joint, GetParam().joint_bound) << h.name << ": " << w.joint_name;
  EXPECT_LE(w.axis, GetParam().axis_bound) << h.name << ": " << w.axis_name;
  print_watched_joints(fitted.skeleton, h);
  const Rig rig = autorig(h.mesh, fitted.skeleton, h.name + ".obj");
  expect_poses(rig, h.mesh, h.name);
}

INSTANTIATE_TEST_SUITE_P(Family, DefaultFitFamily,
                         ::testing::Values(FitCase{"plain", plain, 0.012, 2.5}, FitCase{"proportioned", proportioned, 0.013, 2},
                                           FitCase{"short_fingers", short_fingers, 0.023, 3.5}, FitCase{"spread_fingers", spread_fingers, 0.015, 2.5},
                                           FitCase{"curled", curled, 0.022, 2.5}, FitCase{"tucked_thumb", tucked_thumb, 0.027, 3},
                                           FitCase{"tucked_thumb_30", tucked_thumb_30, 0.017, 4.5}),
                         [](const auto& info) { return info.param.name; });

/// Scaling and aiming the bundled skeleton cannot follow other phalanx proportions; the knuckles
/// read from the skin can.
TEST(DefaultFitProportions, TheScaledDefaultMissesWhatTheKnucklesFind) {
  const FamilyHand h = proportioned();
  FitOptions scaled_only;
  scaled_only.knuckles_from_skin = false;
  const Worst scaled = worst_errors(fit_hand_skeleton(h.mesh, "p.obj", scaled_only).skeleton, h);
  const Worst found = worst_errors(fit_hand_skeleton(h.mesh, "p.obj").skeleton, h);
  std::printf("proportioned: scaled default %.1f%% (%s), knuckles from the skin %.1f%% (%s)\n", 100 * scaled.joint,
              scaled.joint_name.c_str(), 100 * found.joint, found.joint_name.c_str());
  EXPECT_GT(scaled.joint, 0.04);
  EXPECT_LE(found.joint, 0.013);
}

/// Short fingers move the palm's fit of the finger MCPs (the scaled default puts them 3.6% to 3.9%
/// of the hand's length short of the true ones); the knuckles on the back of the hand do not (the
/// middle finger's is the worst, 2.1%: the top of its knuckle is one flat facet on this coarse
/// skin, and the crest's distal end lies at that facet's distal edge).
TEST(DefaultFitMcps, FindsTheFingerMcpsAtTheKnucklesOnTheBack) {
  const FamilyHand h = short_fingers();
  FitOptions scaled_only;
  scaled_only.knuckles_from_skin = false;
  const Skeleton scaled = fit_hand_skeleton(h.mesh, "s.obj", scaled_only).skeleton;
  const Skeleton found = fit_hand_skeleton(h.mesh, "s.obj").skeleton;
  for (const char* mcp : {"index_mcp", "middle_mcp", "ring_mcp", "pinky_mcp"}) {
    std::printf("short_fingers: %s scaled default %.2f%%, from the skin %.2f%%\n", mcp, 100 * joint_error(scaled, h, mcp),
                100 * joint_error(found, h, mcp));
    EXPECT_GT(joint_error(scaled, h, mcp), 0.03) << mcp;
    EXPECT_LE(joint_error(found, h, mcp), 0.023) << mcp;
  }
}

/// A thumb that lies against the palm: past its MCP the cuts' back ray leaves the thumb for the
/// palm's skin, a step in its thickness that is no knuckle. The MCP goes onto the thumb's middle
/// line at the default proportions, and a note says so.
TEST(DefaultFitThumb, ReadsNoKnuckleWhereATuckedThumbMeetsThePalm) {
  const FamilyHand h = tucked_thumb();
  const FittedSkeleton fitted = fit_hand_skeleton(h.mesh, "tucked.obj");
  bool noted = false;
  for (const std::string& note : fitted.notes) noted = noted || note.starts_with("thumb_mcp: no clear knuckle");
  EXPECT_TRUE(noted);
  const double found = joint_error(fitted.skeleton, h, "thumb_mcp");
  std::printf("tucked_thumb: thumb_mcp %.2f%% of the hand's length\n", 100 * found);
  EXPECT_LE(found, 0.028);
}

/// The thumb's MCP sits at its first web, where the cuts through the thumb alone end: it is found
/// from the bulge of the thumb's free side past the web, not kept at the default proportions.
TEST(DefaultFitThumb, FindsTheThumbsMcpFromTheSkin) {
  const FamilyHand h = plain();
  FitOptions scaled_only;
  scaled_only.knuckles_from_skin = false;
  const double scaled = joint_error(fit_hand_skeleton(h.mesh, "plain.obj", scaled_only).skeleton, h, "thumb_mcp");
  const FittedSkeleton fitted = fit_hand_skeleton(h.mesh, "plain.obj");
  for (const std::string& note : fitted.notes) EXPECT_EQ(note.find("thumb_mcp"), std::string::npos) << note;
  const double found = joint_error(fitted.skeleton, h, "thumb_mcp");
  std::printf("plain: thumb_mcp scaled default %.2f%%, from the skin %.2f%% of the hand's length\n", 100 * scaled, 100 * found);
  EXPECT_LE(found, 0.01);
  EXPECT_LT(found, scaled);
}

/// The thumb's MCP from the free side of a thumb of another shape: flatter (wider across, thinner
/// from back to pad) or rounder than the bundled one; its depth under the free side is the mean of
/// the thumb's half-thickness and its half-width, which must hold on either.
TEST(DefaultFitThumb, FindsTheMcpOfAFlatterOrRounderThumb) {
  for (const auto& [name, across, through] : {std::tuple{"flat_thumb", 1.2, 0.85}, std::tuple{"round_thumb", 0.85, 1.15}}) {
    const FamilyHand h = testing::transformed(testing::thumb_shaped_family_hand(HANDRIG_SOURCE_DIR, 1200, across, through, name), kDownY,
                                              {0.01, -0.02, 0.03}, name);
    const FittedSkeleton fitted = fit_hand_skeleton(h.mesh, h.name + ".obj");
    for (const std::string& note : fitted.notes) {
      std::printf("%s: %s\n", h.name.c_str(), note.c_str());
      EXPECT_EQ(note.find("thumb_mcp"), std::string::npos) << name << ": " << note;
    }
    expect_close_skeleton(fitted.skeleton, h);
    const double found = joint_error(fitted.skeleton, h, "thumb_mcp");
    print_watched_joints(fitted.skeleton, h);
    EXPECT_LE(found, 0.01) << name;
  }
}

/// The depth at which the fit puts a finger's PIP and DIP (digit_joints.cpp's kJointDepth, 0.064
/// of the finger's thickness palmward of the cuts' middle) is where the default skeleton has them
/// in the bundled hand: measured in cuts along each finger from its true tip through its true
/// joints, at 1,200 and at 26,000 vertices.
TEST(DefaultFitDepth, TheFingerJointsLieWhereTheDefaultSkeletonHasThem) {
  for (const FamilyHand& h : {testing::bundled_family_hand(HANDRIG_SOURCE_DIR, 1200), testing::subdivided_family_hand(HANDRIG_SOURCE_DIR, 0)}) {
    const Mesh mesh = welded_mesh(h.mesh, weld_equal_positions(h.mesh.positions));
    std::map<std::string, glm::dvec3> c;
    for (const Joint& j : h.truth.joints()) c[j.name] = j.center;
    const glm::dvec3 back = knuckle_frame(c, false).back;
    for (const std::string finger : {"index", "middle", "ring", "pinky"}) {
      DigitProbe probe;
      probe.tip = h.tips.at(finger + "_tip");
      probe.inward = glm::normalize(c.at(finger + "_dip") - probe.tip);
      probe.back = back;
      probe.radius = 0.05 * h.length;
      probe.step = 0.004 * h.length;
      probe.reach = 0.5 * h.length;
      const std::vector<DigitSection> cuts = digit_profile(mesh, probe);
      ASSERT_FALSE(cuts.empty());
      for (const std::string joint : {finger + "_dip", finger + "_pip"}) {
        const DigitSection* nearest = &cuts[0];
        for (const DigitSection& cut : cuts)
          if (glm::distance(cut.centre, c.at(joint)) < glm::distance(nearest->centre, c.at(joint))) nearest = &cut;
        const double depth = -glm::dot(c.at(joint) - nearest->centre, nearest->back) / (nearest->dorsal + nearest->palmar);
        std::printf("%s, %zu vertices: %s %.3f of the finger's thickness palmward\n", h.name.c_str(), mesh.vertex_count(), joint.c_str(), depth);
        EXPECT_NEAR(depth, 0.064, 0.008) << h.name << ": " << joint;
      }
    }
  }
}

/// Put at that depth, the plain member's finger PIPs and DIPs lie within 0.6% of the hand's length
/// of the true ones (on the cuts' middle they lay 0.6% to 0.8% off, towards the back).
TEST(DefaultFitDepth, PutsTheFingerJointsAtTheirDepth) {
  const FamilyHand h = plain();
  const Skeleton fitted = fit_hand_skeleton(h.mesh, "plain.obj").skeleton;
  for (const std::string finger : {"index", "middle", "ring", "pinky"})
    for (const std::string joint : {finger + "_pip", finger + "_dip"}) {
      std::printf("plain: %s %.2f%% of the hand's length\n", joint.c_str(), 100 * joint_error(fitted, h, joint));
      EXPECT_LE(joint_error(fitted, h, joint), 0.006) << joint;
    }
}

/// A big mesh: the bundled hand midpoint-subdivided twice (about 424,000 vertices), in metres,
/// turned about two axes; only the fit (the auto-rig of so big a mesh is a benchmark's matter).
TEST(DefaultFitBig, FindsTheJointsOfAHandOfFourHundredThousandVertices) {
  const FamilyHand h = testing::transformed(testing::subdivided_family_hand(HANDRIG_SOURCE_DIR, 2), kRotated, {0.01, -0.02, 0.03}, "big");
  ASSERT_GT(h.mesh.vertex_count(), 400000u);
  const FittedSkeleton fitted = fit_hand_skeleton(h.mesh, "big.obj");
  EXPECT_FALSE(fitted.left);
  expect_close_skeleton(fitted.skeleton, h);
  print_watched_joints(fitted.skeleton, h);
  EXPECT_LE(worst_errors(fitted.skeleton, h).joint, 0.013);
}

TEST(DefaultFitRefuses, WhatIsNotAHandSayingWhy) {
  const auto message = [](const Mesh& mesh) {
    try {
      fit_hand_skeleton(mesh, "shape.obj");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(message(make_uv_sphere(1, 16, 32)), ::testing::HasSubstr("neither end of its long axis splits into fingers"));
  EXPECT_THAT(message(make_capsule(1, 8, 8, 16, 24)), ::testing::StartsWith("shape.obj: cannot fit the default hand skeleton: "));
}

}  // namespace
}  // namespace handrig
