// glTF hands through the command line: autorig from the file's skeleton and by the fit, the
// skeleton command, pose and validate on a rig whose mesh is a .glb, and a malformed file refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <memory>

#include "cli/run_handrig.h"
#include "support/hand_family.h"

namespace handrig::cli_test {
namespace {

using ::testing::HasSubstr;

const testing::FamilyHand& family_hand() { return testing::metre_hand_down_y(HANDRIG_SOURCE_DIR); }

class CliImport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::make_unique<TempDir>("import");
    testing::write_skinned_gltf(*dir_ / "hand.glb", family_hand(), testing::webxr_name);
  }
  std::unique_ptr<TempDir> dir_;
};

TEST_F(CliImport, AutorigUsesTheFilesSkeletonAndSaysWhichMesh) {
  const RunResult run = run_handrig({"autorig", *dir_ / "hand.glb", "--out", *dir_ / "hand.rig.json"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("note: mesh 'Hand' (skinned, 25 joints)"));
  EXPECT_THAT(run.out, HasSubstr("seam copies welded"));
  EXPECT_THAT(run.out, HasSubstr("skeleton: the file's skeleton (25 joints, right hand"));
  EXPECT_THAT(read_file(*dir_ / "hand.rig.json"), HasSubstr("\"units\": \"m\""));
  const RunResult valid = run_handrig({"validate", *dir_ / "hand.rig.json"});
  EXPECT_EQ(valid.status, 0) << valid.err;
  const RunResult posed = run_handrig({"pose", *dir_ / "hand.rig.json", "--set", "index_pip.flex=90", "--out", *dir_ / "bent.obj"});
  EXPECT_EQ(posed.status, 0) << posed.err;
}

TEST_F(CliImport, SkeletonWritesTheFittedSkeleton) {
  const RunResult run = run_handrig({"skeleton", *dir_ / "hand.glb", "--fit", "--out", *dir_ / "fitted.skeleton.json"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("skeleton: the default skeleton, fitted (right hand), 20 joints"));
  EXPECT_THAT(read_file(*dir_ / "fitted.skeleton.json"), HasSubstr("\"format\": \"handrig-skeleton\""));
}

TEST_F(CliImport, AMalformedFileIsRefusedNamingTheElement) {
  std::ofstream(*dir_ / "bad.gltf") << R"({"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attributes": {"POSITION": 3}}]}],
                                          "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})";
  const RunResult run = run_handrig({"autorig", *dir_ / "bad.gltf", "--out", *dir_ / "bad.rig.json"});
  EXPECT_EQ(run.status, 1);
  EXPECT_THAT(run.err, HasSubstr("bad.gltf: /meshes/0/primitives/0/attributes/POSITION: refers to accessor 3, which does not exist"));
}

TEST_F(CliImport, FitAndSkeletonExcludeEachOther) {
  const RunResult run = run_handrig({"autorig", *dir_ / "hand.glb", "--fit", "--skeleton", "s.json", "--out", *dir_ / "x.json"});
  EXPECT_EQ(run.status, 2);
}

}  // namespace
}  // namespace handrig::cli_test
