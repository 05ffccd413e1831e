// `handrig autorig` on a coarse hand from a glTF file (the family hand of tests/support, 1,200
// vertices in metres): its repair pass (on by default) says what it added, one line a point and the
// counts, and a progress bar runs on stderr: into a file, whole lines (no '\r'), one a stage or a
// tenth; --no-repair skips the pass.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

#include "cli/progress_lines.h"
#include "cli/run_handrig.h"
#include "support/hand_family.h"

namespace handrig::cli_test {
namespace {

using ::testing::HasSubstr;

TEST(CliAutorigRepair, ReportsEveryAddedPointAndShowsProgress) {
  const TempDir dir("autorig_repair");
  const testing::FamilyHand& hand = testing::metre_hand_down_y(HANDRIG_SOURCE_DIR);
  testing::write_skinned_gltf(dir / "hand.glb", hand, testing::webxr_name);
  const RunResult run = run_handrig({"autorig", dir / "hand.glb", "--out", dir / "hand.rig.json"});
  ASSERT_EQ(run.status, 0) << run.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(run.out, m, std::regex("repair: (\\d+) crossing links beyond the webs, (\\d+) points added in (\\d+) rounds, (\\d+) links left")))
      << run.out;
  const int added = std::stoi(m[2]);
  EXPECT_GT(std::stoi(m[1]), 0);  // the coarse hand has links to cut
  EXPECT_GT(added, 0);
  // Links left: those only a point that would pull another digit's skin along could cut.
  EXPECT_LT(std::stoi(m[4]), std::stoi(m[1]));
  int lines = 0;
  const std::regex line("repair: added point \\d+ \\(moved by [^)]+\\) at vertex \\d+, cutting its link to (point \\d+|a cage corner)");
  for (auto it = std::sregex_iterator(run.out.begin(), run.out.end(), line); it != std::sregex_iterator(); ++it) ++lines;
  EXPECT_EQ(lines, added);
  EXPECT_THAT(run.err, HasSubstr("100% done"));
  EXPECT_EQ(run.err.find('\r'), std::string::npos);
  const std::vector<ProgressLine> progress = progress_lines(run.err, "autorig");
  expect_log_progress(progress);
  EXPECT_EQ(progress.back().stage, "done");
  EXPECT_EQ(progress.front().stage, "bones");
  EXPECT_TRUE(std::any_of(progress.begin(), progress.end(), [](const ProgressLine& l) { return l.stage == "repair pass"; }));
  EXPECT_EQ(progress.back().done, -1);  // a fraction of the work: no DONE/TOTAL
  EXPECT_EQ(run_handrig({"validate", dir / "hand.rig.json"}).status, 0);
  // Without the pass: no repair line, and the added points' count fewer control points.
  const RunResult plain = run_handrig({"autorig", dir / "hand.glb", "--out", dir / "plain.rig.json", "--no-repair"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_THAT(plain.out, ::testing::Not(HasSubstr("repair:")));
  const std::regex points("(\\d+) control points");
  std::smatch with, without;
  ASSERT_TRUE(std::regex_search(run.out, with, points)) << run.out;
  ASSERT_TRUE(std::regex_search(plain.out, without, points)) << plain.out;
  EXPECT_EQ(std::stoi(with[1]) - std::stoi(without[1]), added);
  EXPECT_EQ(run_handrig({"autorig", dir / "hand.glb", "--out", dir / "x.rig.json", "--repair", "--no-repair"}).status, 2);
}

}  // namespace
}  // namespace handrig::cli_test
