// `handrig export` and `handrig pose --out P.glb`, run as a user runs them: the files pass Khronos'
// glTF validator (tools/validate_gltf.js over the npm package tools/bootstrap installs into the
// build), the JSON report matches the table, an exported animation's frame equals `handrig pose`
// of that pose within the reported error, and bad usage or input fails with a clear message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_handrig.h"
#include "support/gltf_skin.h"

namespace handrig::cli_test {
namespace {

using ::testing::HasSubstr;

const std::string kFinger = source_path("tests/data/rigs/finger.rig.json");

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

/// Runs the validator on `file`; its summary line in `out`. Skips the test without node.
int validate(const std::string& file, std::string* out) {
  if (std::system("command -v node > /dev/null 2>&1") != 0) return -2;
  const std::string log = file + ".validator.txt";
  const std::string command = "NODE_PATH='" + std::string(HANDRIG_NPM_DIR) + "/node_modules' node '" +
                              source_path("tools/validate_gltf.js") + "' '" + file + "' > '" + log + "' 2>&1";
  const int status = std::system(command.c_str());
  *out = read_file(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

#define EXPECT_VALID_GLTF(file)                                                                        \
  do {                                                                                                 \
    std::string report;                                                                                \
    const int status = validate(file, &report);                                                        \
    if (status == -2) GTEST_SKIP() << "node is not installed: the glTF validator cannot run";         \
    EXPECT_EQ(status, 0) << report << "(status 2: the validator is missing; tools/bootstrap installs it)"; \
    EXPECT_THAT(report, HasSubstr(": 0 errors"));                                                       \
  } while (false)

const char* kAnimation = R"({"format": "handrig-animation", "version": "1.0", "fps": 4,
  "tracks": {"pip.flex": [{"time": 0, "angle": 0}, {"time": 1, "angle": 75, "interpolation": "smooth"}, {"time": 2, "angle": 20}],
             "mcp.flex": [{"time": 0, "angle": 10}, {"time": 1, "angle": 40}],
             "mcp.abduct": [{"time": 0.5, "angle": -12, "interpolation": "step"}]}})";

TEST(CliExport, WritesAValidGlbAndItsReport) {
  const TempDir dir;
  write(dir / "bend.json", kAnimation);
  const RunResult run = run_handrig({"export", kFinger, "--out", dir / "finger.glb", "--correctives", "6", "--animation",
                                     dir / "bend.json", "--json", dir / "report.json"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("(a) fitted LBS, 4 joints"));
  EXPECT_THAT(run.out, HasSubstr("(b) fitted LBS + 6 correctives"));
  EXPECT_THAT(run.out, HasSubstr("(c) LBS, distance weights"));
  EXPECT_VALID_GLTF(dir / "finger.glb");
  const nlohmann::json report = nlohmann::json::parse(read_file(dir / "report.json"));
  EXPECT_EQ(report["format"], "handrig-export-report");
  EXPECT_EQ(report["correctives"], 6);
  const double fitted = report["error"]["fitted_lbs"]["mean"], corrected = report["error"]["with_correctives"]["mean"];
  EXPECT_GT(fitted, corrected);
  EXPECT_GT(corrected, 0);
  EXPECT_NEAR(report["error_mm"]["with_correctives"]["worst"].get<double>(), 10 * report["error"]["with_correctives"]["worst"].get<double>(), 1e-12);
  char row[64];
  std::snprintf(row, sizeof row, "%9.3f", report["error_mm"]["with_correctives"]["mean"].get<double>());
  EXPECT_THAT(run.out, HasSubstr(row));
}

TEST(CliExport, AnimationFrameEqualsPoseWithinTheReportedError) {
  const TempDir dir;
  write(dir / "bend.json", kAnimation);
  ASSERT_EQ(run_handrig({"export", kFinger, "--out", dir / "finger.glb", "--correctives", "6", "--animation", dir / "bend.json",
                         "--json", dir / "report.json"}).status, 0);
  // At 1 s (frame 4): pip.flex 75, mcp.flex 40, mcp.abduct -12.
  write(dir / "frame.json", R"({"format": "handrig-pose", "version": "1.0", "pose": {"pip": {"flex": 75}, "mcp": {"flex": 40, "abduct": -12}}})");
  const RunResult posed = run_handrig({"pose", kFinger, "--pose", dir / "frame.json", "--out", dir / "frame.glb"});
  ASSERT_EQ(posed.status, 0) << posed.err;
  EXPECT_VALID_GLTF(dir / "frame.glb");

  const testing::GltfSkin skin = testing::read_gltf_skin(dir / "finger.glb");
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, dir / "frame.glb")) << err;
  const std::vector<double> p = testing::accessor_values(model, model.meshes[0].primitives[0].attributes.at("POSITION"));
  ASSERT_EQ(p.size(), 3 * skin.positions.size());
  const std::vector<Eigen::Vector3d> frame = testing::animated_gltf_skin(skin, 0, 1.0);
  const nlohmann::json report = nlohmann::json::parse(read_file(dir / "report.json"));
  const double worst_m = report["error"]["with_correctives"]["worst"].get<double>() * 0.01;  // cm -> m
  double worst = 0;
  for (std::size_t v = 0; v < frame.size(); ++v)
    worst = std::max(worst, (frame[v] - Eigen::Vector3d(p[3 * v], p[3 * v + 1], p[3 * v + 2])).norm());
  EXPECT_LE(worst, worst_m + 1e-6);
  EXPECT_GT(worst, 0);  // it is a bake, not the DFFD
}

TEST(CliExport, EightInfluencesAndCentimetres) {
  const TempDir dir;
  const RunResult run = run_handrig({"export", kFinger, "--out", dir / "finger.glb", "--influences", "8", "--units", "cm", "--correctives", "0"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_VALID_GLTF(dir / "finger.glb");
  const testing::GltfSkin skin = testing::read_gltf_skin(dir / "finger.glb");
  EXPECT_EQ(skin.influences, 8);
  EXPECT_TRUE(skin.targets.empty());
  double top = -1e9;
  for (const Eigen::Vector3d& x : skin.positions) top = std::max(top, x.y());
  EXPECT_NEAR(top, 9, 0.05);  // the finger's tip at y = 9 cm
}

/// The finger rig with its mesh in metres ("units": "m"): every length times 0.01, into `dir`.
std::string write_metre_finger(const TempDir& dir) {
  std::ifstream obj(source_path("tests/data/rigs/finger.obj"));
  std::ofstream out(dir / "finger-m.obj");
  for (std::string line; std::getline(obj, line);) {
    if (line.rfind("v ", 0) == 0) {
      double x, y, z;
      std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z);
      char text[128];
      std::snprintf(text, sizeof text, "v %.17g %.17g %.17g", x * 0.01, y * 0.01, z * 0.01);
      line = text;
    }
    out << line << "\n";
  }
  nlohmann::json rig = nlohmann::json::parse(read_file(kFinger));
  rig["units"] = "m";
  rig["mesh"]["path"] = "finger-m.obj";
  const auto scale = [](nlohmann::json& v) { for (auto& x : v) x = x.get<double>() * 0.01; };
  for (auto& p : rig["control_points"]) {
    scale(p["position"]);
    if (p.contains("offset")) p["offset"] = p["offset"].get<double>() * 0.01;
  }
  for (auto& j : rig["skeleton"]["joints"]) scale(j["center"]);
  write(dir / "finger-m.rig.json", rig.dump(1));
  return dir / "finger-m.rig.json";
}

TEST(CliExport, AMetreRigIsWrittenAtItsSizeWithTheSameErrorInMillimetres) {
  const TempDir dir;
  const std::string metre = write_metre_finger(dir);
  const RunResult run = run_handrig({"export", metre, "--out", dir / "m.glb", "--correctives", "4", "--json", dir / "m.json"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("(units m)"));
  EXPECT_VALID_GLTF(dir / "m.glb");
  double top = -1e9;
  for (const Eigen::Vector3d& x : testing::read_gltf_skin(dir / "m.glb").positions) top = std::max(top, x.y());
  EXPECT_NEAR(top, 0.09, 0.0005);  // the tip at 9 cm, in metres as in the centimetre rig's export
  ASSERT_EQ(run_handrig({"export", metre, "--out", dir / "cm.glb", "--units", "cm", "--correctives", "0"}).status, 0);
  top = -1e9;
  for (const Eigen::Vector3d& x : testing::read_gltf_skin(dir / "cm.glb").positions) top = std::max(top, x.y());
  EXPECT_NEAR(top, 9, 0.05);
  // The same hand in centimetres: the report in metres, the same millimetres.
  ASSERT_EQ(run_handrig({"export", kFinger, "--out", dir / "c.glb", "--correctives", "4", "--json", dir / "c.json"}).status, 0);
  const nlohmann::json m = nlohmann::json::parse(read_file(dir / "m.json")), c = nlohmann::json::parse(read_file(dir / "c.json"));
  EXPECT_EQ(m["units"], "m");
  EXPECT_NEAR(m["hand_size"].get<double>(), 0.01 * c["hand_size"].get<double>(), 1e-9);
  for (const char* skin : {"fitted_lbs", "with_correctives", "distance_lbs"})
    for (const char* what : {"mean", "worst"}) {
      const double mm = c["error_mm"][skin][what].get<double>();
      EXPECT_NEAR(m["error_mm"][skin][what].get<double>(), mm, 1e-3 * mm + 1e-9) << skin << " " << what;
      EXPECT_NEAR(m["error"][skin][what].get<double>(), mm / 1000, 1e-3 * mm / 1000 + 1e-12) << skin << " " << what;
    }
}

TEST(CliExport, BadUsageAndBadInput) {
  const TempDir dir;
  EXPECT_EQ(run_handrig({"export", kFinger}).status, 2);
  EXPECT_EQ(run_handrig({"export", kFinger, "--out", dir / "a.glb", "--influences", "5"}).status, 2);
  EXPECT_EQ(run_handrig({"export", kFinger, "--out", dir / "a.glb", "--units", "in"}).status, 2);
  EXPECT_EQ(run_handrig({"export", kFinger, "--out", dir / "a.obj"}).status, 2);
  write(dir / "bad.json", R"({"format": "handrig-animation", "version": "1.0", "fps": 30, "tracks": {"dip.flex": [{"time": 0, "angle": 1}]}})");
  const RunResult bad = run_handrig({"export", kFinger, "--out", dir / "a.glb", "--animation", dir / "bad.json"});
  EXPECT_EQ(bad.status, 1);
  EXPECT_THAT(bad.err, HasSubstr(dir / "bad.json" + ": /tracks/dip.flex: the skeleton has no joint \"dip\""));
  EXPECT_FALSE(std::filesystem::exists(dir / "a.glb"));
}

}  // namespace
}  // namespace handrig::cli_test
