// The pose library and the Pose panel's pose arithmetic (src/editor/pose_library.h): the bundled
// poses read against the bundled skeleton, blending, copying and mirroring one digit onto another.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "dffd/error.h"
#include "editor/pose_library.h"
#include "rig/pose_file.h"
#include "rig/skeleton.h"
#include "rig/skeleton_file.h"

namespace handrig::editor {
namespace {

using ::testing::HasSubstr;

const std::string kAssets = std::string(HANDRIG_SOURCE_DIR) + "/assets";

Skeleton hand_skeleton() { return read_skeleton(kAssets + "/hand.skeleton.json"); }

TEST(PoseLibrary, TheEightBundledPosesReadAgainstTheBundledSkeleton) {
  const Skeleton skeleton = hand_skeleton();
  const std::vector<LibraryPose> poses = library_poses(kAssets + "/poses");
  std::vector<std::string> names;
  for (const LibraryPose& p : poses) {
    names.push_back(p.name);
    const PoseAngles pose = read_pose(p.path, skeleton);
    for (const auto& [joint, dofs] : pose) {
      const int j = *skeleton.find(joint);
      for (const auto& [dof, angle] : dofs) {
        const Dof& d = skeleton.joint(j).dofs[*skeleton.find_dof(j, dof)];
        EXPECT_GE(angle, d.min) << p.name << " " << joint << "." << dof;
        EXPECT_LE(angle, d.max) << p.name << " " << joint << "." << dof;
      }
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"fist", "ok-sign", "pinch", "point", "relaxed", "rest", "spread", "tripod-grip"}));
  EXPECT_TRUE(library_poses(kAssets + "/no-such-folder").empty());
}

TEST(PoseLibrary, BlendingGoesFromTheCurrentPoseToTheTargetRestWhereItSaysNothing) {
  const Skeleton skeleton = hand_skeleton();
  JointAngles from = skeleton.rest_angles();
  const int pip = *skeleton.find("index_pip"), mcp = *skeleton.find("middle_mcp");
  from[pip][0] = 10;
  from[mcp][1] = 8;
  const PoseAngles target{{"index_pip", {{"flex", 90}}}};
  const PoseAngles half = blended_pose(skeleton, from, target, 0.5);
  EXPECT_EQ(half.at("index_pip").at("flex"), 50);
  EXPECT_EQ(half.at("middle_mcp").at("abduct"), 4);  // towards rest
  EXPECT_EQ(half.at("middle_mcp").at("flex"), 0);
  EXPECT_EQ(blended_pose(skeleton, from, target, 1).at("index_pip").at("flex"), 90);
  EXPECT_EQ(blended_pose(skeleton, from, target, 0).at("index_pip").at("flex"), 10);
  EXPECT_EQ(blended_pose(skeleton, from, target, 0.333).at("index_pip").at("flex"), 36.6) << "rounded to the tenth shown";
  EXPECT_THROW(blended_pose(skeleton, from, PoseAngles{{"elbow", {{"flex", 1}}}}, 1), InputError);
}

TEST(PoseLibrary, CopyingADigitSetsTheOtherDigitsJointsOfTheSameNames) {
  const Skeleton skeleton = hand_skeleton();
  JointAngles angles = skeleton.rest_angles();
  angles[*skeleton.find("index_mcp")] = {40, -5};
  angles[*skeleton.find("index_pip")][0] = 70;
  angles[*skeleton.find("index_dip")][0] = 30;
  angles[*skeleton.find("ring_pip")][0] = 11;
  const PoseAngles copied = copied_digit_pose(skeleton, angles, "index", "middle");
  EXPECT_EQ(copied.at("middle_mcp").at("flex"), 40);
  EXPECT_EQ(copied.at("middle_mcp").at("abduct"), -5);
  EXPECT_EQ(copied.at("middle_pip").at("flex"), 70);
  EXPECT_EQ(copied.at("middle_dip").at("flex"), 30);
  EXPECT_EQ(copied.at("index_pip").at("flex"), 70) << "the source stays";
  EXPECT_EQ(copied.at("ring_pip").at("flex"), 11) << "other digits stay";
  try {
    copied_digit_pose(skeleton, angles, "index", "wrist");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no joints in common"));
  }
}

/// The largest entry of a - b.
double largest_difference(const glm::dmat3& a, const glm::dmat3& b) {
  double d = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

TEST(PoseLibrary, MirroringADigitGivesTheMirrorImageOfItsJointsTurns) {
  const Skeleton skeleton = hand_skeleton();
  // The bundled hand's abduction axes point one way for index and middle, the other for ring and
  // pinky: a copy is a mirror image from index to ring but not from index to middle.
  for (const auto& [from, to] : {std::pair{"index", "ring"}, {"index", "middle"}, {"pinky", "ring"}, {"middle", "pinky"}}) {
    SCOPED_TRACE(std::string(from) + " -> " + to);
    JointAngles angles = skeleton.rest_angles();
    const int source = *skeleton.find(std::string(from) + "_mcp"), target = *skeleton.find(std::string(to) + "_mcp");
    angles[source] = {35, 12};
    angles[*skeleton.find(std::string(from) + "_pip")][0] = 60;
    const PoseAngles mirrored = mirrored_digit_pose(skeleton, angles, from, to);
    EXPECT_EQ(mirrored.at(std::string(to) + "_pip").at("flex"), 60) << "flexion keeps its sign";
    EXPECT_EQ(mirrored.at(std::string(to) + "_mcp").at("flex"), 35);
    // The target's turn is the source's reflected across the plane between the two digits.
    const glm::dvec3 n = glm::normalize(skeleton.joint(*skeleton.find(std::string(to) + "_cmc")).center -
                                        skeleton.joint(*skeleton.find(std::string(from) + "_cmc")).center);
    const glm::dmat3 reflect = glm::dmat3(1.0) - 2.0 * glm::outerProduct(n, n);
    const glm::dmat3 expected = reflect * joint_rotation(skeleton.joint(source), angles[source]) * reflect;
    // Closer to it than with the abduction the other way (the skeletons' digits are not exact
    // mirror images, so neither is exact).
    const auto& m = mirrored.at(std::string(to) + "_mcp");
    const double mirror_error = largest_difference(joint_rotation(skeleton.joint(target), {m.at("flex"), m.at("abduct")}), expected);
    const double other_error = largest_difference(joint_rotation(skeleton.joint(target), {m.at("flex"), -m.at("abduct")}), expected);
    EXPECT_LT(mirror_error, 0.2);
    EXPECT_LT(mirror_error, other_error - 0.15);
  }
}

}  // namespace
}  // namespace handrig::editor
