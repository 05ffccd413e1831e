// DFFD job files (src/rig/dffd_job.h) and the JSON reading layer under them (src/rig/json_reader.h):
// a good job reads to the right values and runs; every class of bad job is rejected with a message
// that starts with the file name and names the JSON pointer.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <glm/gtc/matrix_access.hpp>
#include <unistd.h>

#include "dffd/error.h"
#include "dffd/finite.h"
#include "mesh/mesh_io.h"
#include "rig/dffd_job.h"
#include "rig/json_reader.h"

namespace handrig {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kJobs = std::string(HANDRIG_SOURCE_DIR) + "/tests/data/jobs/";

/// The message of the InputError `f` throws ("" and a test failure if it throws none).
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return "";
}

/// A job file written into a fresh temporary folder; its mesh is the fixture cube, by absolute path.
class TempJob {
 public:
  explicit TempJob(const std::string& text) {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (char& c : name)
      if (c == '/') c = '_';
    dir_ = std::filesystem::temp_directory_path() / ("handrig-test-job-" + std::to_string(::getpid()) + "-" + name);
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / "job.json").string();
    std::ofstream(path_) << text;
  }
  ~TempJob() { std::filesystem::remove_all(dir_); }
  const std::string& path() const { return path_; }

 private:
  std::filesystem::path dir_;
  std::string path_;
};

/// A minimal valid job around `body` (members after the mesh, which is the cube fixture).
std::string job_text(const std::string& body) {
  return R"({"format": "handrig-dffd-job", "version": "1.0", "mesh": ")" + kJobs + "cube.obj\", " + body + "}";
}

const std::string kFourPoints = R"("control_points": [
  {"rest": [-1, -1, -1], "deformed": [-1, -1, -1]},
  {"rest": [3, -1, -1], "deformed": [3, -1, -1]},
  {"rest": [-1, 3, -1], "deformed": [-1, 3, -1]},
  {"rest": [-1, -1, 3], "deformed": [-1, -1, 3]}])";

// ---- json_reader ----

TEST(JsonReader, PointerNamesFileAndEscapedPath) {
  const JsonFile file = JsonFile::parse(R"({"a/b": {"c~d": [0, "x"]}})", "t.json");
  const JsonValue v = file.root().at("a/b").at("c~d").elements()[1];
  EXPECT_EQ(v.pointer(), "/a~1b/c~0d/1");
  EXPECT_EQ(input_error([&] { v.number(); }), "t.json: /a~1b/c~0d/1: expected a number, got a string");
}

TEST(JsonReader, ValuesSurviveMovingTheFile) {
  JsonFile first = JsonFile::parse(R"({"a": [1, 2]})", "t.json");
  const JsonValue a = first.root().at("a");
  const JsonFile second = std::move(first);
  EXPECT_EQ(a.elements()[1].number(), 2);
  EXPECT_EQ(input_error([&] { a.string(); }), "t.json: /a: expected a string, got an array");
}

TEST(JsonReader, MissingFieldNamesItsPointer) {
  const JsonFile file = JsonFile::parse(R"({"a": {}})", "t.json");
  EXPECT_EQ(input_error([&] { file.root().at("a").at("b"); }), "t.json: /a/b: required field is missing");
  EXPECT_FALSE(file.root().at("a").find("b").has_value());
}

TEST(JsonReader, NullCountsAsAbsentForOptionalFields) {
  const JsonFile file = JsonFile::parse(R"({"a": null})", "t.json");
  EXPECT_FALSE(file.root().find("a").has_value());
}

TEST(JsonReader, SyntaxErrorGivesLineAndColumn) {
  const std::string message = input_error([] { JsonFile::parse("{\n  \"a\": 1,\n  \"b\" 2\n}", "t.json"); });
  EXPECT_THAT(message, StartsWith("t.json: line 3, column 7: "));
  EXPECT_THAT(message, HasSubstr("expected ':'"));
}

TEST(JsonReader, TruncatedFileIsASyntaxError) {
  EXPECT_THAT(input_error([] { JsonFile::parse("[1, 2", "t.json"); }), StartsWith("t.json: line 1, column"));
  EXPECT_THAT(input_error([] { JsonFile::parse("", "t.json"); }), StartsWith("t.json: line 1, column"));
}

TEST(JsonReader, NumberOverflowNamesPointerAndPosition) {
  const std::string message = input_error([] { JsonFile::parse("{\"a\": [1,\n -1e400]}", "t.json"); });
  EXPECT_THAT(message, StartsWith("t.json: /a/1: number -1e400 is out of range"));
  EXPECT_THAT(message, HasSubstr("line 2"));
}

TEST(JsonReader, DuplicateKeyIsRejected) {
  EXPECT_THAT(input_error([] { JsonFile::parse(R"({"a": {"b": 1, "b": 2}})", "t.json"); }),
              StartsWith("t.json: /a/b: duplicate key \"b\""));
}

TEST(JsonReader, Integers) {
  const JsonFile file = JsonFile::parse(R"({"i": 3, "f": 3.0, "h": 2.5, "big": 1e30, "neg": -2})", "t.json");
  const JsonValue root = file.root();
  EXPECT_EQ(root.at("i").integer(), 3);
  EXPECT_EQ(root.at("f").integer(), 3);
  EXPECT_EQ(root.at("neg").integer(), -2);
  EXPECT_THAT(input_error([&] { root.at("h").integer(); }), HasSubstr("/h: expected an integer, got 2.5"));
  EXPECT_THAT(input_error([&] { root.at("big").integer(); }), HasSubstr("/big: expected an integer"));
  EXPECT_THAT(input_error([&] { root.at("neg").int_in(0, 10); }),
              HasSubstr("/neg: expected an integer from 0 to 10, got -2"));
  EXPECT_THAT(input_error([&] { root.at("i").int_in(0, 2); }), HasSubstr("/i: expected an integer from 0 to 2, got 3"));
}

TEST(JsonReader, FixedSizeNumberArrays) {
  const JsonFile file = JsonFile::parse(R"({"p": [1, 2, 3], "q": [1, 2], "r": 5})", "t.json");
  const glm::dvec3 p = file.root().at("p").vec3();
  EXPECT_EQ(p, (glm::dvec3{1, 2, 3}));
  EXPECT_EQ(input_error([&] { file.root().at("q").vec3(); }),
            "t.json: /q: expected an array of 3 numbers, got 2 elements");
  EXPECT_EQ(input_error([&] { file.root().at("r").vec3(); }),
            "t.json: /r: expected an array of 3 numbers, got a number");
}

TEST(JsonReader, HeaderChecksFormatAndMajorVersion) {
  EXPECT_EQ(JsonFile::parse(R"({"format": "x", "version": "1.7", "extra": 1})", "t.json").check_header("x", 1).minor,
            7);
  EXPECT_THAT(
      input_error([] { JsonFile::parse(R"({"format": "y", "version": "1.0"})", "t.json").check_header("x", 1); }),
      StartsWith("t.json: /format: expected \"x\", got \"y\""));
  EXPECT_THAT(
      input_error([] { JsonFile::parse(R"({"format": "x", "version": "2.0"})", "t.json").check_header("x", 1); }),
      StartsWith("t.json: /version: version 2.0 is not supported"));
  for (const char* bad : {"1", "1.x", "v1.0", "1.0.0", ".1", "1."})
    EXPECT_THAT(
        input_error([&] {
          JsonFile::parse(std::string(R"({"format": "x", "version": ")") + bad + "\"}", "t.json").check_header("x", 1);
        }),
        StartsWith("t.json: /version: expected \"MAJOR.MINOR\""))
        << bad;
  EXPECT_THAT(input_error([] { JsonFile::parse(R"({"version": "1.0"})", "t.json").check_header("x", 1); }),
              StartsWith("t.json: /format: required field is missing"));
  EXPECT_THAT(input_error([] { JsonFile::parse("[]", "t.json").check_header("x", 1); }),
              StartsWith("t.json: expected a JSON object at the top level, got an array"));
}

TEST(JsonReader, UnreadableFileIsNamed) {
  EXPECT_THAT(input_error([] { JsonFile::read("/nonexistent/handrig/x.json"); }),
              StartsWith("/nonexistent/handrig/x.json: no such file"));
}

// ---- the good job ----

TEST(DffdJob, GoodJobReadsToItsValues) {
  const std::string path = kJobs + "good.job.json";
  const DffdJob job = read_dffd_job(path);
  EXPECT_EQ(job.path, path);
  EXPECT_EQ(std::filesystem::path(job.mesh_path), std::filesystem::path(kJobs + "cube.obj").lexically_normal());
  EXPECT_EQ(job.options.degree, 3);
  EXPECT_TRUE(job.options.cage.enabled);
  EXPECT_EQ(job.options.cage.scale, 2.0);
  ASSERT_EQ(job.controls.size(), 11u);
  ASSERT_EQ(job.pose.positions.size(), 11u);
  ASSERT_EQ(job.pose.jacobians.size(), 11u);
  EXPECT_TRUE(job.pose.weights.empty());

  EXPECT_EQ(job.controls[0].rest, (glm::dvec3{-0.5, -0.5, -0.5}));
  EXPECT_EQ(job.pose.positions[1], (glm::dvec3{-0.5, -0.25, 1.5}));
  EXPECT_EQ(job.controls[2].weight, 2.5);
  EXPECT_EQ(job.controls[0].weight, 1.0);
  ASSERT_TRUE(job.pose.jacobians[3].has_value());
  EXPECT_EQ(*job.pose.jacobians[3], glm::dmat3(glm::dvec3{0.5, 0, 0}, glm::dvec3{0, 1, 0}, glm::dvec3{0, 0, 2}));
  EXPECT_FALSE(job.pose.jacobians[0].has_value());
  EXPECT_EQ(job.controls[8].kind, PointKind::Inflation);
  EXPECT_EQ(job.controls[8].weight, 1.5);
  EXPECT_EQ(job.controls[9].kind, PointKind::Standard);
  EXPECT_EQ(job.controls[0].kind, PointKind::Standard);
  EXPECT_EQ(job.controls[10].kind, PointKind::Constraint);
  EXPECT_EQ(job.controls[10].vertex, 25);
  EXPECT_FALSE(job.controls[0].vertex.has_value());
}

TEST(DffdJob, DefaultsAndRelativeMeshPath) {
  const TempJob file(R"({"format": "handrig-dffd-job", "version": "1.4", "mesh": "m.obj", )" + kFourPoints + "}");
  std::ofstream(std::filesystem::path(file.path()).parent_path() / "m.obj") << "v 0 0 0\n";
  const DffdJob job = read_dffd_job(file.path());
  EXPECT_EQ(job.mesh_path, (std::filesystem::path(file.path()).parent_path() / "m.obj").string());
  EXPECT_EQ(job.options.degree, 3);
  EXPECT_TRUE(job.options.cage.enabled);
  EXPECT_EQ(job.options.cage.scale, 1.5);
  EXPECT_EQ(job.controls.size(), 4u);
}

TEST(DffdJob, JacobianIsReadRowByRow) {
  const TempJob file(job_text(R"("control_points": [
  {"rest": [-1, -1, -1], "deformed": [-1, -1, -1], "jacobian": [1, 2, 3, 4, 5, 6, 7, 8, 9]},
  {"rest": [3, -1, -1], "deformed": [3, -1, -1]},
  {"rest": [-1, 3, -1], "deformed": [-1, 3, -1]},
  {"rest": [-1, -1, 3], "deformed": [-1, -1, 3]}])"));
  const DffdJob job = read_dffd_job(file.path());
  ASSERT_TRUE(job.pose.jacobians[0].has_value());
  const glm::dmat3& J = *job.pose.jacobians[0];
  EXPECT_EQ(glm::row(J, 0), (glm::dvec3{1, 2, 3}));  // the file's first three numbers: row 0
  EXPECT_EQ(glm::column(J, 0), (glm::dvec3{1, 4, 7}));
  EXPECT_EQ((J * glm::dvec3{1, 0, 0}), (glm::dvec3{1, 4, 7}));
}

TEST(DffdJob, CageNoneAndDegreeOne) {
  const TempJob file(job_text(R"("degree": 1, "cage": {"kind": "none"}, )" + kFourPoints));
  const DffdJob job = read_dffd_job(file.path());
  EXPECT_EQ(job.options.degree, 1);
  EXPECT_FALSE(job.options.cage.enabled);
}

TEST(DffdJob, GoodJobRunsAndFollowsItsConstraintPoint) {
  const DffdJob job = read_dffd_job(kJobs + "good.job.json");
  const Mesh rest = read_mesh(job.mesh_path);
  const Mesh out = run_dffd_job(job);
  ASSERT_EQ(out.vertex_count(), rest.vertex_count());
  EXPECT_EQ(out.triangles, rest.triangles);
  const glm::dvec3 bound = out.positions[25];
  EXPECT_NEAR(bound.x, 1.1, 1e-12);
  EXPECT_NEAR(bound.y, 1.0, 1e-12);
  EXPECT_NEAR(bound.z, 1.0, 1e-12);
  for (const glm::dvec3& p : out.positions) EXPECT_TRUE(is_finite(p));
}

TEST(DffdJob, IdentityJobKeepsTheMesh) {
  const DffdJob job = read_dffd_job(kJobs + "identity.job.json");
  const Mesh rest = read_mesh(job.mesh_path);
  const Mesh out = apply_dffd_job(job, rest);
  for (std::size_t v = 0; v < rest.vertex_count(); ++v)
    EXPECT_LT(glm::distance(out.positions[v], rest.positions[v]), 1e-12) << v;
}

TEST(DffdJob, ResultKeepsUvsAndDropsStaleNormals) {
  const DffdJob job = read_dffd_job(kJobs + "identity.job.json");
  Mesh rest = read_mesh(job.mesh_path);
  rest.uvs = {{0, 0}};
  rest.uv_triangles.assign(rest.face_count(), {0, 0, 0});
  rest.normals = {{0, 0, 1}};
  rest.normal_triangles.assign(rest.face_count(), {0, 0, 0});
  const Mesh out = apply_dffd_job(job, rest);
  EXPECT_EQ(out.uvs, rest.uvs);
  EXPECT_EQ(out.uv_triangles, rest.uv_triangles);
  EXPECT_TRUE(out.normals.empty());
  EXPECT_TRUE(out.normal_triangles.empty());
}

// ---- one fixture per class of bad job ----

struct BadJob {
  const char* file;
  std::vector<std::string> expected;  ///< substrings of the message (the JSON pointer first)
};

void PrintTo(const BadJob& bad, std::ostream* os) { *os << bad.file; }

class BadJobTest : public ::testing::TestWithParam<BadJob> {};

TEST_P(BadJobTest, IsRejectedNamingFileAndPointer) {
  const std::string path = kJobs + GetParam().file;
  // Reading finds most problems; those that need the mesh show up when the job runs.
  const std::string message = input_error([&] { run_dffd_job(read_dffd_job(path)); });
  EXPECT_THAT(message, StartsWith(path + ": "));
  for (const std::string& part : GetParam().expected) EXPECT_THAT(message, HasSubstr(part));
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadJobTest,
    ::testing::Values(
        BadJob{"bad-syntax.job.json", {": line 4, column 3: ", "syntax error"}},
        BadJob{"bad-format.job.json", {": /format: ", "\"handrig-rig\""}},
        BadJob{"bad-major-version.job.json", {": /version: ", "2.0", "not supported"}},
        BadJob{"bad-missing-mesh.job.json", {": /mesh: required field is missing"}},
        BadJob{"bad-mesh-file-missing.job.json", {": /mesh: ", "no-such-mesh.obj", "does not exist"}},
        BadJob{"bad-wrong-type.job.json", {": /control_points/3/rest/1: expected a number, got a string"}},
        BadJob{"bad-non-finite.job.json", {": /control_points/2/deformed/0: ", "1e999", "out of range"}},
        BadJob{"bad-degree.job.json", {": /degree: degree must be 1 or 3, got 2"}},
        BadJob{"bad-jacobian-size.job.json", {": /control_points/3/jacobian: expected an array of 9 numbers, got 8"}},
        BadJob{"bad-negative-weight.job.json", {": /control_points/4/weight: ", "greater than 0", "-1"}},
        BadJob{"bad-constraint-out-of-range.job.json",
               {": /control_points/10/constraint_vertex: ", "vertex 26 is out of range", "26 vertices"}},
        BadJob{"bad-constraint-away.job.json", {": /control_points/10/rest: ", "must sit on its vertex", "vertex 25"}},
        BadJob{"bad-duplicate-points.job.json", {": /control_points/5/rest: ", "same place as /control_points/2"}},
        BadJob{"bad-too-few-points.job.json", {": /control_points: ", "at least 4 control points, got 3"}},
        BadJob{"bad-coplanar-points.job.json", {": /control_points: ", "plane"}}),
    [](const auto& info) {
      std::string name = info.param.file;
      name = name.substr(4, name.find(".job.json") - 4);
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

// ---- bad values that need no fixture of their own ----

struct BadBody {
  std::string body;
  std::string expected;
};

class BadBodyTest : public ::testing::TestWithParam<BadBody> {};

TEST_P(BadBodyTest, IsRejected) {
  const TempJob file(job_text(GetParam().body));
  const std::string message = input_error([&] { read_dffd_job(file.path()); });
  EXPECT_THAT(message, StartsWith(file.path() + ": " + GetParam().expected));
}

INSTANTIATE_TEST_SUITE_P(
    Inline, BadBodyTest,
    ::testing::Values(
        BadBody{R"("cage": {"kind": "sphere"}, )" + kFourPoints, "/cage/kind: expected \"box\" or \"none\""},
        BadBody{R"("cage": {"scale": 2}, )" + kFourPoints, "/cage/kind: required field is missing"},
        BadBody{R"("cage": {"kind": "box", "scale": 1}, )" + kFourPoints,
                "/cage/scale: cage scale must be greater than 1"},
        BadBody{R"("cage": "box", )" + kFourPoints, "/cage: expected an object, got a string"},
        BadBody{R"("degree": "3", )" + kFourPoints, "/degree: degree must be 1 or 3, got a string"},
        BadBody{R"("control_points": {})", "/control_points: expected an array, got an object"},
        BadBody{R"("control_points": [1])", "/control_points/0: expected an object, got a number"},
        BadBody{R"("control_points": [{"rest": [0, 0, 0]}])", "/control_points/0/deformed: required field is missing"},
        BadBody{R"("control_points": [{"rest": [0, 0, 0], "deformed": [0, 0, 0], "kind": "wobbly"}])",
                "/control_points/0/kind: expected \"standard\" or \"inflation\""},
        BadBody{R"("control_points": [{"rest": [0, 0, 0], "deformed": [0, 0, 0], "kind": "constraint"}])",
                "/control_points/0/kind: a constraint point needs \"constraint_vertex\""},
        BadBody{R"("control_points": [{"rest": [0, 0, 0], "deformed": [0, 0, 0], "kind": "inflation",
                   "constraint_vertex": 0}])",
                "/control_points/0/kind: a point with \"constraint_vertex\" is a constraint point"},
        BadBody{R"("control_points": [{"rest": [0, 0, 0], "deformed": [0, 0, 0], "constraint_vertex": -1}])",
                "/control_points/0/constraint_vertex: expected an integer >= 0, got -1"},
        BadBody{R"("control_points": [{"rest": [0, 0, 0], "deformed": [0, 0, 0], "weight": 0}])",
                "/control_points/0/weight: weight must be greater than 0"}));

TEST(DffdJob, TwoConstraintPointsOnOneVertex) {
  const TempJob file(job_text(R"("control_points": [
    {"rest": [-1, -1, -1], "deformed": [-1, -1, -1]},
    {"rest": [3, -1, -1], "deformed": [3, -1, -1]},
    {"rest": [-1, 3, -1], "deformed": [-1, 3, -1]},
    {"rest": [-1, -1, 3], "deformed": [-1, -1, 3]},
    {"rest": [0, 0, 0], "deformed": [0, 0, 0], "constraint_vertex": 0},
    {"rest": [0, 0, 1e-9], "deformed": [0, 0, 0], "constraint_vertex": 0}])"));
  const DffdJob job = read_dffd_job(file.path());
  EXPECT_THAT(input_error([&] { check_dffd_job_mesh(job, read_mesh(job.mesh_path)); }),
              StartsWith(file.path() +
                         ": /control_points/5/constraint_vertex: vertex 0 is already bound to /control_points/4"));
}

}  // namespace
}  // namespace handrig
