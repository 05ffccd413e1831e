// Editing an animation as the timeline does (src/editor/animation_edit.h): keys set, replaced,
// moved and deleted, key_pose over joints, the file name beside the rig.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dffd/error.h"
#include "editor/animation_edit.h"
#include "editor_fixture.h"

namespace handrig::editor {
namespace {

using ::testing::HasSubstr;

TEST(AnimationEdit, KeysGoInTimeOrderTracksInNameOrderAndAKeyAtTheSameTimeIsReplaced) {
  Animation a;
  set_key(a, "pip", "flex", 1.0, 40, Interpolation::Linear);
  set_key(a, "mcp", "flex", 0.5, 10, Interpolation::Smooth);
  set_key(a, "pip", "flex", 0.0, 0, Interpolation::Smooth);
  set_key(a, "pip", "flex", 1.0 + 1e-9, 50, Interpolation::Step);
  ASSERT_EQ(a.tracks.size(), 2u);
  EXPECT_EQ(a.tracks[0].joint, "mcp");
  EXPECT_EQ(a.tracks[1].joint, "pip");
  ASSERT_EQ(a.tracks[1].keys.size(), 2u);
  EXPECT_EQ(a.tracks[1].keys[0].time, 0.0);
  EXPECT_EQ(a.tracks[1].keys[1].angle, 50);
  EXPECT_EQ(a.tracks[1].keys[1].interpolation, Interpolation::Step);
  EXPECT_EQ(key_times(a), (std::vector<double>{0.0, 0.5, 1.0 + 1e-9}));
  EXPECT_EQ(parse_animation(animation_text(a), "a.json"), a) << "what the timeline makes is a valid file";
  EXPECT_THROW(set_key(a, "pip", "flex", -1, 0, Interpolation::Linear), InputError);
}

TEST(AnimationEdit, KeyPoseKeysEveryDofOfTheChosenJointsAtTheirAngles) {
  const Editor editor = testing::finger_editor();
  const Skeleton& skeleton = editor.state().rig().skeleton;
  JointAngles angles = skeleton.rest_angles();
  const int pip = *skeleton.find("pip"), mcp = *skeleton.find("mcp");
  angles[pip][0] = 70;
  angles[mcp] = {20, -5};
  Animation a;
  EXPECT_EQ(key_pose(a, skeleton, angles, {pip}, 0.25, Interpolation::Smooth), 1);
  ASSERT_EQ(a.tracks.size(), 1u);
  EXPECT_EQ(a.tracks[0].keys[0].angle, 70);
  EXPECT_EQ(key_pose(a, skeleton, angles, {}, 1, Interpolation::Linear), 3);  // mcp.flex, mcp.abduct, pip.flex
  EXPECT_EQ(sample_animation(a, 1).at("mcp").at("abduct"), -5);
  EXPECT_EQ(sample_animation(a, 1).at("pip").at("flex"), 70);
}

TEST(AnimationEdit, MovingAndDeletingTheKeysAtOneTime) {
  Animation a;
  set_key(a, "pip", "flex", 0, 0, Interpolation::Linear);
  set_key(a, "pip", "flex", 1, 60, Interpolation::Linear);
  set_key(a, "mcp", "flex", 1, 30, Interpolation::Linear);
  set_key(a, "pip", "flex", 2, 0, Interpolation::Linear);
  EXPECT_EQ(move_keys_at(a, 1, 1.5), 2);
  EXPECT_EQ(key_times(a), (std::vector<double>{0, 1.5, 2}));
  const Animation before = a;
  try {
    move_keys_at(a, 1.5, 2.5);
    ADD_FAILURE() << "a key moved past its neighbour";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("track pip.flex"));
  }
  EXPECT_EQ(a, before) << "a refused move changes nothing";
  EXPECT_EQ(delete_keys_at(a, 1.5), 2);
  ASSERT_EQ(a.tracks.size(), 1u) << "mcp.flex had only that key: its track goes";
  EXPECT_EQ(a.tracks[0].keys.size(), 2u);
  EXPECT_EQ(delete_keys_at(a, 7), 0);
}

TEST(AnimationEdit, TheFileLivesBesideTheRig) {
  EXPECT_EQ(animation_path_for("/r/hand.rig.json"), "/r/hand.anim.json");
  EXPECT_EQ(animation_path_for("finger.json"), "finger.anim.json");
  EXPECT_EQ(animation_path_for(""), "");
}

}  // namespace
}  // namespace handrig::editor
