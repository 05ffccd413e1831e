// The pose library and the Pose panel's pose arithmetic (src/editor/pose_library.h): the bundled
// poses read against the bundled skeleton, blending, copying one digit to another.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dffd/error.h"
#include "editor/pose_library.h"
#include "rig/pose_file.h"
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

}  // namespace
}  // namespace handrig::editor
