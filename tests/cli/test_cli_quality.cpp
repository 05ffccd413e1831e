// `handrig quality` as a user runs it: --help, bad usage and input, the table naming the rig, and
// --json read back against values known by hand for the test finger (tests/data/rigs).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/run_handrig.h"
#include "support/hand_family.h"

namespace handrig::cli_test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kFinger = source_path("tests/data/rigs/finger.rig.json");

TEST(CliQuality, HelpPrintsTheUsageAndSucceeds) {
  const RunResult run = run_handrig({"quality", "--help"});
  EXPECT_EQ(run.status, 0);
  EXPECT_THAT(run.out, HasSubstr("usage: handrig quality RIG.json"));
  EXPECT_THAT(run.out, HasSubstr("--baseline"));
  EXPECT_THAT(run_handrig({"--help"}).out, HasSubstr("handrig quality RIG.json"));
}

TEST(CliQuality, BadUsageExitsWithTwoAndBadInputWithOne) {
  EXPECT_EQ(run_handrig({"quality"}).status, 2);
  EXPECT_EQ(run_handrig({"quality", kFinger, "--baseline", "spline"}).status, 2);
  EXPECT_EQ(run_handrig({"quality", kFinger, "--frobnicate"}).status, 2);
  const RunResult missing = run_handrig({"quality", "no-such.rig.json"});
  EXPECT_EQ(missing.status, 1);
  EXPECT_THAT(missing.err, HasSubstr("no-such.rig.json"));
  const RunResult no_weights = run_handrig({"quality", kFinger, "--baseline", "file"});
  EXPECT_EQ(no_weights.status, 1);
  EXPECT_THAT(no_weights.err, HasSubstr("has no skin weights"));
  const RunResult digit = run_handrig({"quality", kFinger, "--digit", "thumb"});
  EXPECT_EQ(digit.status, 1);
  EXPECT_THAT(digit.err, HasSubstr("--digit thumb"));
}

TEST(CliQuality, TheJsonReportOfTheFingerHoldsWhatIsKnownByHand) {
  TempDir dir;
  {
    std::ofstream(dir / "rest.pose.json") << R"({"format": "handrig-pose", "version": "1.0", "pose": {"pip": {"flex": 0}}})";
  }
  const RunResult run = run_handrig({"quality", kFinger, "--pose", dir / "rest.pose.json", "--json", dir / "q.json"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("finger.rig.json: "));  // the table names the rig it measured
  EXPECT_THAT(run.out, HasSubstr("| MCP 90 | DFFD degree 3 + inflation |"));
  EXPECT_THAT(run.out, HasSubstr("note: no fist"));
  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "q.json"));
  EXPECT_EQ(j["format"], "handrig-quality");
  EXPECT_EQ(j["rig"], "finger.rig.json");
  EXPECT_EQ(j["units"], "cm");
  EXPECT_NEAR(j["hand_length"].get<double>(), 7.0, 1e-9);  // mcp at y = 2, the tip at y = 9
  EXPECT_EQ(j["methods"], nlohmann::json({"DFFD degree 3 + inflation", "LBS, distance weights", "DQS, distance weights"}));
  ASSERT_EQ(j["poses"].size(), 3u);
  EXPECT_EQ(j["poses"][0]["kind"], "PIP 90");
  EXPECT_EQ(j["poses"][1]["kind"], "MCP 90");
  EXPECT_EQ(j["poses"][2]["kind"], "rest.pose.json");
  for (const auto& [method, m] : j["poses"][0]["methods"].items()) {
    EXPECT_TRUE(m["rigidity"].is_null()) << method;  // a PIP bend carries nothing
    EXPECT_TRUE(m["crosstalk_beyond_webs"].is_null()) << method;  // one digit
    EXPECT_EQ(m["non_finite"], 0) << method;
  }
  for (const auto& [method, m] : j["poses"][1]["methods"].items()) {
    ASSERT_FALSE(m["rigidity"].is_null()) << method;  // the pip's bone rides on the mcp
    EXPECT_NEAR(m["rigidity_fraction"].get<double>(), m["rigidity"].get<double>() / 7.0, 1e-12) << method;
  }
  for (const auto& [method, m] : j["poses"][2]["methods"].items()) {
    EXPECT_EQ(m["turned_over"], 0) << method;
    EXPECT_NEAR(m["skin_volume_change"].get<double>(), 0, 1e-9) << method;
    EXPECT_EQ(m["intersecting_pairs"], 0) << method;
    EXPECT_EQ(m["inside_vertices"], 0) << method;
    EXPECT_EQ(m["seams_opened"], 0) << method;
  }
  ASSERT_EQ(j["worst"].size(), 9u);  // 3 kinds of pose x 3 methods
}

TEST(CliQuality, OneBaselineAlone) {
  TempDir dir;
  const RunResult run = run_handrig({"quality", kFinger, "--baseline", "distance", "--json", dir / "q.json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "q.json"));
  EXPECT_EQ(j["methods"], nlohmann::json({"DFFD degree 3 + inflation", "LBS, distance weights"}));
}

TEST(CliQuality, AFamilyHandsOwnWeightsAreTheFileBaselineAndNeverReachAnotherDigit) {
  // The family hand's blended weights give each vertex its own digit's bones only (and the bone
  // across its nearest joint): bending one digit moves no other digit's skin, a segment carried
  // beyond the next joint moves rigidly, and seam copies (equal weights) stay together.
  TempDir dir;
  const testing::FamilyHand& hand = testing::metre_hand_down_y(HANDRIG_SOURCE_DIR);
  testing::write_skinned_gltf(dir / "hand.glb", hand, testing::webxr_name, {}, testing::FamilyWeights::blended);
  ASSERT_EQ(run_handrig({"autorig", dir / "hand.glb", "--out", dir / "hand.rig.json"}).status, 0);
  const RunResult run = run_handrig({"quality", dir / "hand.rig.json", "--digit", "middle", "--baseline", "file", "--json", dir / "q.json", "--where"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("hand.rig.json: "));
  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "q.json"));
  // --where: the other digits' vertex the DFFD moved most in each bend, if one moved at all (at
  // rest the DFFD leaves a vertex whose neighbours all stay exactly where it was).
  for (const auto& pose : j["poses"]) {
    const std::string where = "middle " + pose["kind"].get<std::string>() + ", DFFD degree 3 + inflation:";
    if (pose["methods"]["DFFD degree 3 + inflation"]["crosstalk_beyond_webs_fraction"].get<double>() > 0)
      EXPECT_THAT(run.out, HasSubstr(where));
    else
      EXPECT_THAT(run.out, Not(HasSubstr(where)));
  }
  EXPECT_EQ(j["units"], "m");
  EXPECT_EQ(j["methods"], nlohmann::json({"DFFD degree 3 + inflation", "LBS, the file's weights"}));
  ASSERT_EQ(j["poses"].size(), 3u);  // the middle finger's PIP, MCP, DIP
  for (const auto& pose : j["poses"]) {
    const auto& file = pose["methods"]["LBS, the file's weights"];
    EXPECT_LT(file["crosstalk_beyond_webs_fraction"].get<double>(), 1e-12) << pose["kind"];  // rounding of the weights' sum
    EXPECT_LT(file["crosstalk_webs_fraction"].get<double>(), 1e-12) << pose["kind"];
    EXPECT_EQ(file["seams_opened"], 0) << pose["kind"];
    if (!file["rigidity"].is_null()) EXPECT_LT(file["rigidity_fraction"].get<double>(), 1e-9) << pose["kind"];
  }
  EXPECT_FALSE(j["poses"][1]["methods"]["LBS, the file's weights"]["rigidity"].is_null());  // MCP 90 carries two segments
}

}  // namespace
}  // namespace handrig::cli_test
