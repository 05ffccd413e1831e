// File > Open of a rig whose mesh is a glTF or FBX file runs the auto-rig's hand checks: errors
// naming the joint, notes on the skin, one status line; a rig on an OBJ is left as it was.
#include <gtest/gtest.h>

#include "editor/open_hand_checks.h"
#include "mesh/mesh_io.h"
#include "rig/rig_file.h"

namespace handrig::editor {
namespace {

/// `skeleton` with `joint`'s flex axis reversed.
Skeleton reversed_flex(const Skeleton& skeleton, const std::string& joint) {
  std::vector<Joint> joints = skeleton.joints();
  Joint& j = joints[*skeleton.find(joint)];
  j.dofs[0].axis = -j.dofs[0].axis;
  return Skeleton(std::move(joints));
}

RigDocument bundled_as(const std::string& mesh_file) {
  const std::string assets = std::string(HANDRIG_SOURCE_DIR) + "/assets/";
  return {"hand.rig.json", mesh_file, read_rig(assets + "hand.rig.json"), read_mesh(assets + "hand.obj")};
}

TEST(OpenHandChecks, OnlyForMeshesBroughtInFromElsewhere) {
  EXPECT_TRUE(is_imported_mesh_file("/a/hand.GLB"));
  EXPECT_TRUE(is_imported_mesh_file("hand.gltf"));
  EXPECT_TRUE(is_imported_mesh_file("hand.fbx"));
  EXPECT_FALSE(is_imported_mesh_file("hand.obj"));
  EXPECT_FALSE(is_imported_mesh_file(""));
  RigDocument obj = bundled_as("hand.obj");
  obj.rig.skeleton = reversed_flex(obj.rig.skeleton, "index_pip");
  const OpenFindings none = open_hand_checks(obj);
  EXPECT_TRUE(none.errors.empty() && none.notes.empty());
  EXPECT_EQ(open_status("hand.rig.json", none), "opened hand.rig.json");
}

TEST(OpenHandChecks, ABackwardsFlexAxisIsAnErrorNamingTheJoint) {
  RigDocument document = bundled_as("hand.glb");
  EXPECT_TRUE(open_hand_checks(document).errors.empty());
  document.rig.skeleton = reversed_flex(document.rig.skeleton, "index_pip");
  const OpenFindings findings = open_hand_checks(document);
  ASSERT_EQ(findings.errors.size(), 1u);
  EXPECT_NE(findings.errors[0].find("joint index_pip"), std::string::npos) << findings.errors[0];
  EXPECT_NE(open_status("hand.rig.json", findings).find("opened hand.rig.json; joint index_pip: its flex axis would bend"), std::string::npos);
}

TEST(OpenHandChecks, ASeamCopyIsANote) {
  RigDocument document = bundled_as("hand.fbx");
  // The first triangle's first corner moved onto a copy of its vertex, as a uv seam splits it.
  document.mesh.positions.push_back(document.mesh.positions[document.mesh.triangles[0][0]]);
  document.mesh.triangles[0][0] = static_cast<int>(document.mesh.positions.size()) - 1;
  const OpenFindings findings = open_hand_checks(document);
  EXPECT_TRUE(findings.errors.empty());
  ASSERT_EQ(findings.notes.size(), 1u);
  EXPECT_NE(findings.notes[0].find("1 seam copies welded"), std::string::npos) << findings.notes[0];
  EXPECT_EQ(open_status("r.json", findings), "opened r.json; " + findings.notes[0]);
}

}  // namespace
}  // namespace handrig::editor
