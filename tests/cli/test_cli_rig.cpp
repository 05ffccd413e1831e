// `handrig validate RIG.json` and `handrig pose RIG.json ... --out OUT.obj`, run as a user runs
// them, on the one-finger rig of tests/data/rigs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "mesh/mesh_io.h"
#include "run_handrig.h"

namespace handrig::cli_test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kRig = source_path("tests/data/rigs/finger.rig.json");

/// The finger rig's text with its mesh path replaced by `mesh` (absolute), and `edit` applied.
std::string finger_rig_text(const std::string& mesh) {
  std::string text = read_file(kRig);
  const std::string from = "\"path\": \"finger.obj\"";
  text.replace(text.find(from), from.size(), "\"path\": \"" + mesh + "\"");
  return text;
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(CliValidate, GoodRigPrintsOneLineSummary) {
  const RunResult run = run_handrig({"validate", kRig});
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out, kRig + ": valid: 2 joints, 2 wrinkles, 119 control points (96 standard, 22 constraint, 1 inflation), mesh " +
                         source_path("tests/data/rigs/finger.obj") + " with 370 vertices\n");
}

TEST(CliValidate, BadRigExitsOneNamingFileAndPointer) {
  const std::string bad = source_path("tests/data/rigs/bad/dangling-axis-point.rig.json");
  const RunResult run = run_handrig({"validate", bad});
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, bad + ": /wrinkles/1/axis_points/1: control point 77 does not exist\n");
}

TEST(CliValidate, WarningsArePrintedButDoNotFail) {
  const TempDir dir;
  std::string text = finger_rig_text(source_path("tests/data/rigs/finger.obj"));
  // A standard point near the pip joint that no wrinkle names.
  const std::string first = "\"control_points\": [";
  text.insert(text.find(first) + first.size(),
              R"({"id": 9000, "kind": "standard", "position": [0, 5.2, 1.4], "weight": 1},)");
  write_text(dir / "lonely.rig.json", text);
  const RunResult run = run_handrig({"validate", dir / "lonely.rig.json"});
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("lonely.rig.json: warning: control point 9000 is in no wrinkle"));
  EXPECT_THAT(run.out, HasSubstr("120 control points"));
}

TEST(CliValidate, Usage) {
  EXPECT_EQ(run_handrig({"validate"}).status, 2);
  EXPECT_EQ(run_handrig({"validate", kRig, kRig}).status, 2);
  EXPECT_EQ(run_handrig({"validate", "--help"}).status, 0);
}

TEST(CliPose, KeepsVertexOrderFacesAndTextureCoordinates) {
  const TempDir dir;
  Mesh mesh = read_mesh(source_path("tests/data/rigs/finger.obj"));
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) mesh.uvs.push_back({v * 0.001, 1 - v * 0.002});
  mesh.uv_triangles = mesh.triangles;
  write_mesh(dir / "finger_uv.obj", mesh);
  write_text(dir / "finger.rig.json", finger_rig_text(dir / "finger_uv.obj"));

  const RunResult run = run_handrig({"pose", dir / "finger.rig.json", "--set", "pip.flex=90", "--out", dir / "posed.obj"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_THAT(run.out, HasSubstr("posed 370 vertices"));
  const Mesh posed = read_mesh(dir / "posed.obj");
  EXPECT_EQ(posed.triangles, mesh.triangles);
  EXPECT_EQ(posed.uvs, mesh.uvs);
  EXPECT_EQ(posed.uv_triangles, mesh.uv_triangles);
  // The base stays, the tip (vertex 369, the top pole at (0, 9, 0)) turns 90 degrees about pip:
  // towards -z (the palm). DFFD moves it close to its rigid place, not exactly onto it.
  EXPECT_NEAR(glm::distance(posed.positions[0], mesh.positions[0]), 0, 1e-12);
  EXPECT_NEAR(posed.positions[369].y, 5, 0.3);
  EXPECT_NEAR(posed.positions[369].z, -4, 0.3);
}

TEST(CliPose, ClampsToLimitsWithAWarning) {
  const TempDir dir;
  const RunResult over = run_handrig({"pose", kRig, "--set", "pip.flex=130", "--out", dir / "over.obj"});
  ASSERT_EQ(over.status, 0) << over.err;
  EXPECT_EQ(over.err, "handrig: warning: pip.flex: 130 clamped to 110 (its limit)\n");
  const RunResult at = run_handrig({"pose", kRig, "--set", "pip.flex=110", "--out", dir / "at.obj"});
  ASSERT_EQ(at.status, 0) << at.err;
  EXPECT_EQ(read_file(dir / "over.obj"), read_file(dir / "at.obj"));
}

TEST(CliPose, PoseFileAndSetsOnTop) {
  const TempDir dir;
  write_text(dir / "bent.pose.json", R"({"format": "handrig-pose", "version": "1.0", "pose": {"mcp": {"flex": 30}, "pip": {"flex": 10}}})");
  const RunResult a = run_handrig({"pose", kRig, "--pose", dir / "bent.pose.json", "--set", "pip.flex=60", "--out", dir / "a.obj"});
  const RunResult b = run_handrig({"pose", kRig, "--set", "mcp.flex=30", "--set", "pip.flex=60", "--out", dir / "b.obj"});
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(read_file(dir / "a.obj"), read_file(dir / "b.obj"));
  const RunResult rest = run_handrig({"pose", kRig, "--out", dir / "rest.obj"});
  EXPECT_NE(read_file(dir / "a.obj"), read_file(dir / "rest.obj"));
}

TEST(CliPose, BadInput) {
  const TempDir dir;
  const RunResult unknown = run_handrig({"pose", kRig, "--set", "dip.flex=10", "--out", dir / "x.obj"});
  EXPECT_EQ(unknown.status, 1);
  EXPECT_EQ(unknown.err, "--set: the skeleton has no joint \"dip\"\n");
  const RunResult malformed = run_handrig({"pose", kRig, "--set", "pip=10", "--out", dir / "x.obj"});
  EXPECT_EQ(malformed.status, 2);
  EXPECT_THAT(malformed.err, HasSubstr("--set pip=10: expected JOINT.DOF=DEGREES"));
  EXPECT_EQ(run_handrig({"pose", kRig, "--set", "pip.flex=ten", "--out", dir / "x.obj"}).status, 2);
  EXPECT_EQ(run_handrig({"pose", kRig}).status, 2);
  write_text(dir / "bad.pose.json", R"({"format": "handrig-pose", "version": "1.0", "pose": {"pip": {"bend": 3}}})");
  const RunResult bad_pose = run_handrig({"pose", kRig, "--pose", dir / "bad.pose.json", "--out", dir / "x.obj"});
  EXPECT_EQ(bad_pose.status, 1);
  EXPECT_THAT(bad_pose.err, StartsWith(dir / "bad.pose.json" + ": /pose/pip/bend: joint pip has no DOF \"bend\""));
  EXPECT_FALSE(std::filesystem::exists(dir / "x.obj"));
}

}  // namespace
}  // namespace handrig::cli_test
