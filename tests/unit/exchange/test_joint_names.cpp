// The naming schemes mapped onto the default hand's joints, and the user's joint map.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dffd/error.h"
#include "exchange/joint_names.h"
#include "support/temp_dir.h"

namespace handrig::exchange {
namespace {

std::string mapped(const std::string& name) {
  const std::optional<MappedName> m = map_joint_name(name);
  return m ? m->joint : "-";
}
Side side(const std::string& name) { return map_joint_name(name)->side; }

TEST(JointNames, WebXr) {
  EXPECT_EQ(mapped("wrist"), "wrist");
  EXPECT_EQ(mapped("thumb-metacarpal"), "thumb_cmc");
  EXPECT_EQ(mapped("thumb-phalanx-proximal"), "thumb_mcp");
  EXPECT_EQ(mapped("thumb-phalanx-distal"), "thumb_ip");
  EXPECT_EQ(mapped("thumb-tip"), "thumb_tip");
  EXPECT_EQ(mapped("index-finger-metacarpal"), "index_cmc");
  EXPECT_EQ(mapped("index-finger-phalanx-proximal"), "index_mcp");
  EXPECT_EQ(mapped("middle-finger-phalanx-intermediate"), "middle_pip");
  EXPECT_EQ(mapped("ring-finger-phalanx-distal"), "ring_dip");
  EXPECT_EQ(mapped("pinky-finger-tip"), "pinky_tip");
}

TEST(JointNames, OpenXr) {
  EXPECT_EQ(mapped("XR_HAND_JOINT_WRIST_EXT"), "wrist");
  EXPECT_EQ(mapped("XR_HAND_JOINT_LITTLE_INTERMEDIATE_EXT"), "pinky_pip");
  EXPECT_EQ(mapped("XR_HAND_JOINT_THUMB_METACARPAL_EXT"), "thumb_cmc");
  EXPECT_EQ(mapped("XR_HAND_JOINT_PALM_EXT"), "-");  // the palm's centre is no joint of the rig
}

TEST(JointNames, MixamoWithItsSide) {
  EXPECT_EQ(mapped("mixamorig:RightHand"), "wrist");
  EXPECT_EQ(mapped("mixamorig:RightHandIndex1"), "index_mcp");
  EXPECT_EQ(mapped("mixamorig:RightHandIndex3"), "index_dip");
  EXPECT_EQ(mapped("mixamorig:RightHandThumb1"), "thumb_cmc");
  EXPECT_EQ(mapped("mixamorig:LeftHandPinky4"), "pinky_tip");
  EXPECT_EQ(side("mixamorig:LeftHandPinky4"), Side::Left);
  EXPECT_EQ(side("mixamorig:RightHandThumb2"), Side::Right);
  EXPECT_EQ(mapped("mixamorig:RightForeArm"), "-");
}

TEST(JointNames, UnrealAndRigify) {
  EXPECT_EQ(mapped("hand_r"), "wrist");
  EXPECT_EQ(mapped("index_01_r"), "index_mcp");
  EXPECT_EQ(mapped("thumb_03_l"), "thumb_ip");
  EXPECT_EQ(side("thumb_03_l"), Side::Left);
  EXPECT_EQ(mapped("index_metacarpal_r"), "index_cmc");
  EXPECT_EQ(mapped("lowerarm_r"), "-");
  EXPECT_EQ(mapped("f_index.01.R"), "index_mcp");
  EXPECT_EQ(mapped("DEF-f_middle.02.R"), "middle_pip");
  EXPECT_EQ(mapped("thumb.01.L"), "thumb_cmc");
  EXPECT_EQ(mapped("palm.03.R"), "ring_cmc");
  EXPECT_EQ(mapped("hand.R"), "wrist");
}

class JointMap : public testing::TempDirTest {};

TEST_F(JointMap, ReadsAndRefusesUnknownTargets) {
  const std::string good = write_text("m.json", R"({"format": "handrig-joint-map", "version": "1.0", "joints": {"B_Idx1": "index_mcp"}})");
  EXPECT_EQ(read_joint_map(good).at("B_Idx1"), "index_mcp");
  const std::string bad = write_text("b.json", R"({"format": "handrig-joint-map", "version": "1.0", "joints": {"B_Idx1": "index_knuckle"}})");
  try {
    read_joint_map(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("b.json: /joints/B_Idx1: \"index_knuckle\" is not a joint of the default hand"));
  }
}

}  // namespace
}  // namespace handrig::exchange
