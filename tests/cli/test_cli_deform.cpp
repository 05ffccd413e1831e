// `handrig deform JOB.json --out OUT.obj`, run as a user runs it: the output mesh is read back and
// checked against the input (vertex order, faces, identity and translation reproduced).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "dffd/box3.h"
#include "dffd/error.h"
#include "mesh/mesh_io.h"
#include "run_handrig.h"

namespace handrig::cli_test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string job(const std::string& name) { return source_path("tests/data/jobs/" + name); }

double mesh_size(const Mesh& mesh) {
  Box3 box;
  for (const glm::dvec3& p : mesh.positions) box.extend(p);
  return box.diagonal();
}

/// Runs `handrig deform JOB --out OUT`, expecting success; returns the output mesh.
Mesh deform(const std::string& job_path, const std::string& out, RunResult* run_out = nullptr) {
  const RunResult run = run_handrig({"deform", job_path, "--out", out});
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  if (run_out) *run_out = run;
  return read_mesh(out);
}

TEST(CliDeform, GoodJobKeepsVerticesAndFaces) {
  const TempDir dir;
  RunResult run;
  const Mesh out = deform(job("good.job.json"), dir / "out.obj", &run);
  const Mesh in = read_mesh(job("cube.obj"));
  EXPECT_EQ(out.vertex_count(), in.vertex_count());
  EXPECT_EQ(out.triangles, in.triangles);
  EXPECT_THAT(run.out, HasSubstr("26 vertices"));
  EXPECT_THAT(run.out, HasSubstr("11 control points"));
  EXPECT_THAT(run.out, HasSubstr("degree 3"));
  EXPECT_THAT(run.out, HasSubstr(dir / "out.obj"));
  EXPECT_EQ(run.out.find('\n'), run.out.size() - 1) << "a one-line summary";
  // The constraint point of the job carries its vertex exactly.
  EXPECT_NEAR(glm::distance(out.positions[25], glm::dvec3{1.1, 1, 1}), 0, 1e-12);
}

TEST(CliDeform, IdentityJobReproducesTheInput) {
  const TempDir dir;
  const Mesh out = deform(job("identity.job.json"), dir / "out.obj");
  const Mesh in = read_mesh(job("cube.obj"));
  ASSERT_EQ(out.vertex_count(), in.vertex_count());
  const double tolerance = 1e-9 * mesh_size(in);
  for (std::size_t v = 0; v < in.vertex_count(); ++v)
    EXPECT_LE(glm::distance(out.positions[v], in.positions[v]), tolerance) << "vertex " << v;
}

TEST(CliDeform, TranslatedJobTranslatesTheMesh) {
  const TempDir dir;
  const Mesh out = deform(job("translated.job.json"), dir / "out.obj");
  const Mesh in = read_mesh(job("cube.obj"));
  ASSERT_EQ(out.vertex_count(), in.vertex_count());
  const glm::dvec3 t{0.25, -0.5, 1.0};
  // The deform sums single-precision coefficients (DffdOptions::double_coefficients off): the
  // stated bound is 1e-6 of the mesh's size.
  const double tolerance = 1e-6 * mesh_size(in);
  for (std::size_t v = 0; v < in.vertex_count(); ++v)
    EXPECT_LE(glm::distance(out.positions[v], in.positions[v] + t), tolerance) << "vertex " << v;
}

TEST(CliDeform, OutputFormatFollowsTheExtension) {
  const TempDir dir;
  const Mesh out = deform(job("identity.job.json"), dir / "out.off");
  EXPECT_EQ(out.vertex_count(), read_mesh(job("cube.obj")).vertex_count());
}

TEST(CliDeform, BadJobExits1WithOneLineNamingFileAndPointer) {
  const TempDir dir;
  const std::string path = job("bad-degree.job.json");
  const RunResult run = run_handrig({"deform", path, "--out", dir / "out.obj"});
  EXPECT_EQ(run.status, 1);
  EXPECT_THAT(run.err, StartsWith(path + ": /degree: "));
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "one line: " << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_FALSE(std::filesystem::exists(dir / "out.obj"));
}

TEST(CliDeform, BadJobsNeedingTheMeshExit1) {
  const TempDir dir;
  for (const char* name :
       {"bad-constraint-out-of-range.job.json", "bad-coplanar-points.job.json", "bad-syntax.job.json"}) {
    const RunResult run = run_handrig({"deform", job(name), "--out", dir / "out.obj"});
    EXPECT_EQ(run.status, 1) << name;
    EXPECT_THAT(run.err, StartsWith(job(name) + ": ")) << name;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << name;
  }
}

TEST(CliDeform, MissingJobFileExits1) {
  const TempDir dir;
  const RunResult run = run_handrig({"deform", dir / "nope.json", "--out", dir / "out.obj"});
  EXPECT_EQ(run.status, 1);
  EXPECT_THAT(run.err, StartsWith(dir / "nope.json" + ": "));
}

TEST(CliDeform, UnwritableOutputExits1) {
  const TempDir dir;
  const RunResult run = run_handrig({"deform", job("identity.job.json"), "--out", dir / "no-such-folder/out.obj"});
  EXPECT_EQ(run.status, 1);
  EXPECT_THAT(run.err, HasSubstr("out.obj"));
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << run.err;
}

TEST(CliDeform, UnknownOutputExtensionExits1) {
  const TempDir dir;
  const RunResult run = run_handrig({"deform", job("identity.job.json"), "--out", dir / "out.xyz"});
  EXPECT_EQ(run.status, 1);
  EXPECT_THAT(run.err, HasSubstr("out.xyz"));
}

/// The bundled example bends the upper half of its tube 45 degrees about the knuckle axis (x
/// through (0, 5, 0)): the tip follows the rotation, the base stays.
TEST(CliDeform, BundledExampleBendsTheFinger) {
  const TempDir dir;
  const Mesh in = read_mesh(source_path("assets/example-tube.obj"));
  const Mesh out = deform(source_path("assets/example.job.json"), dir / "finger.obj");
  ASSERT_EQ(out.vertex_count(), in.vertex_count());
  EXPECT_EQ(out.triangles, in.triangles);
  const double pi = std::acos(-1.0);
  const double c = std::cos(pi / 4), s = std::sin(pi / 4);
  const auto rotated = [&](const glm::dvec3& p) { return glm::dvec3{p.x, 5 + c * (p.y - 5) - s * p.z, s * (p.y - 5) + c * p.z}; };
  double tip_error = 0, base_error = 0;
  for (std::size_t v = 0; v < in.vertex_count(); ++v) {
    const glm::dvec3& p = in.positions[v];
    if (p.y > 8) tip_error = std::max(tip_error, glm::distance(out.positions[v], rotated(p)));
    if (p.y < 2) base_error = std::max(base_error, glm::distance(out.positions[v], p));
  }
  EXPECT_LT(tip_error, 0.1) << "the tip turns with the rotation (tube radius 1)";
  EXPECT_LT(base_error, 0.05) << "the base stays";
  // The tip pole itself (the last vertex, at (0, 10, 0)) ends near (0, 5 + 5 cos 45, 5 sin 45).
  EXPECT_LT(glm::distance(out.positions.back(), rotated(in.positions.back())), 0.1);
}

}  // namespace
}  // namespace handrig::cli_test
