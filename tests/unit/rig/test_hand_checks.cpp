// The hand checks on the bundled hand's skeleton and skin, and on skeletons broken on purpose.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mesh/mesh_io.h"
#include "mesh/vertex_weld.h"
#include "rig/hand_checks.h"
#include "rig/knuckle_frame.h"
#include "rig/skeleton_file.h"

namespace handrig {
namespace {

using ::testing::HasSubstr;

const std::string kAssets = std::string(HANDRIG_SOURCE_DIR) + "/assets/";

Skeleton bundled() { return read_skeleton(kAssets + "hand.skeleton.json"); }

std::string all_errors(const HandFindings& f) { return joined_errors(f); }

TEST(HandChecks, TheBundledHandPasses) {
  const Skeleton s = bundled();
  EXPECT_EQ(all_errors(check_hand_skeleton(s, false)), "");
  const HandFindings skin = check_hand_skin(read_mesh(kAssets + "hand.obj"), s);
  EXPECT_EQ(all_errors(skin), "");
  EXPECT_TRUE(skin.notes.empty());  // closed, no seams
}

TEST(HandChecks, TheBundledHandIsARightHand) {
  std::map<std::string, glm::dvec3> centres;
  const Skeleton s = bundled();
  for (const Joint& j : s.joints()) centres[j.name] = j.center;
  EXPECT_FALSE(left_from_geometry(centres));
  for (auto& [name, c] : centres) c.x = -c.x;
  EXPECT_TRUE(left_from_geometry(centres));
}

TEST(HandChecks, ABackwardsFlexAxisIsNamed) {
  std::vector<Joint> joints = bundled().joints();
  for (Joint& j : joints)
    if (j.name == "ring_pip") j.dofs[0].axis = -j.dofs[0].axis;
  const HandFindings f = check_hand_skeleton(Skeleton(joints), false);
  ASSERT_EQ(f.errors.size(), 1u);
  EXPECT_THAT(f.errors[0], HasSubstr("joint ring_pip: its flex axis would bend the digit backwards"));
  // The same skeleton taken for a left hand: every other flex axis is backwards, ring_pip's is not.
  const HandFindings left = check_hand_skeleton(Skeleton(joints), true);
  EXPECT_THAT(all_errors(left), ::testing::Not(HasSubstr("ring_pip")));
  EXPECT_THAT(all_errors(left), HasSubstr("joint index_pip"));
}

TEST(HandChecks, ADofNameOtherThanFlexAbductDeviationIsNamed) {
  std::vector<Joint> joints = bundled().joints();
  for (Joint& j : joints)
    if (j.name == "index_dip") j.dofs[0].name = "flexion";
  EXPECT_THAT(all_errors(check_hand_skeleton(Skeleton(joints), false)),
              HasSubstr("joint index_dip: DOF \"flexion\" is none of flex, abduct, deviation"));
}

TEST(HandChecks, MissingAndExtraJoints) {
  std::vector<Joint> joints;
  const Skeleton s = bundled();
  for (const Joint& j : s.joints())
    if (j.name != "thumb_ip") joints.push_back(j);  // the last joint: no index shifts
  Joint extra = joints.back();
  extra.name = "sixth_finger";
  joints.push_back(extra);
  const HandFindings f = check_hand_skeleton(Skeleton(joints), false);
  EXPECT_THAT(all_errors(f), HasSubstr("joint thumb_ip: missing"));
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_THAT(f.notes[0], HasSubstr("joint sixth_finger: not a joint of the default hand"));
}

TEST(HandChecks, AJointOutsideTheSkinIsNamed) {
  std::vector<Joint> joints = bundled().joints();
  for (Joint& j : joints)
    if (j.name == "middle_pip") j.center.z += 30;  // far out of the back of the hand
  EXPECT_THAT(all_errors(check_hand_skin(read_mesh(kAssets + "hand.obj"), Skeleton(joints))),
              HasSubstr("joint middle_pip: its centre lies outside the skin"));
}

TEST(HandChecks, SeamsAndAnOpenSkinAreNotes) {
  Mesh mesh = read_mesh(kAssets + "hand.obj");
  // Split vertex 0 of its first triangle: a copy at the same place.
  mesh.positions.push_back(mesh.positions[mesh.triangles[0][0]]);
  mesh.triangles[0][0] = static_cast<int>(mesh.positions.size()) - 1;
  HandFindings f = check_hand_skin(mesh, bundled());
  EXPECT_EQ(all_errors(f), "");
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_THAT(f.notes[0], HasSubstr("mesh: 1 seam copies welded"));
  mesh.triangles.pop_back();
  f = check_hand_skin(mesh, bundled());
  EXPECT_THAT(f.notes.back(), HasSubstr("mesh: open, 3 boundary edges"));
}

}  // namespace
}  // namespace handrig
