// `handrig --help`, `--version` and bad usage, run as a user runs them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "handrig/version.h"
#include "run_handrig.h"

namespace handrig::cli_test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

const std::string kJob = source_path("tests/data/jobs/good.job.json");

TEST(Cli, HelpListsTheCommandsThatExist) {
  const RunResult run = run_handrig({"--help"});
  EXPECT_EQ(run.status, 0);
  EXPECT_THAT(run.out, HasSubstr("handrig deform JOB.json --out OUT.obj"));
  EXPECT_THAT(run.out, HasSubstr("handrig pose RIG.json"));
  EXPECT_THAT(run.out, HasSubstr("handrig validate RIG.json"));
  EXPECT_THAT(run.out, HasSubstr("handrig --version"));
  EXPECT_THAT(run.out, HasSubstr("handrig autorig MESH"));
  EXPECT_THAT(run.out, HasSubstr("handrig morph RIG.json"));
  EXPECT_THAT(run.out, HasSubstr("handrig script SCRIPT.txt"));
  EXPECT_THAT(run.out, HasSubstr("handrig render RIG.json"));
  EXPECT_EQ(run.err, "");
}

TEST(Cli, VersionPrintsTheVersion) {
  const RunResult run = run_handrig({"--version"});
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.out, std::string("handrig ") + kVersion + "\n");
}

TEST(Cli, NoArgumentsWithoutADisplayRendersTheBundledHandInstead) {
  // With a display, `handrig` opens the editor window (tests/ui); here there must be none.
  const TempDir dir;
  const std::string tmp = dir / "";
  ::unsetenv("DISPLAY");
  ::setenv("TMPDIR", tmp.c_str(), 1);
  const RunResult run = run_handrig({});
  ::unsetenv("TMPDIR");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("no display"));
  EXPECT_THAT(run.err + run.out, HasSubstr("handrig-hand.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "handrig-hand.png"));
}

TEST(Cli, DeformHelp) {
  const RunResult run = run_handrig({"deform", "--help"});
  EXPECT_EQ(run.status, 0);
  EXPECT_THAT(run.out, StartsWith("usage: handrig deform JOB.json --out OUT.obj"));
}

struct BadUsage {
  std::vector<std::string> args;
  std::string message;
};

void PrintTo(const BadUsage& bad, std::ostream* os) {
  for (const std::string& a : bad.args) *os << a << " ";
}

class CliBadUsage : public ::testing::TestWithParam<BadUsage> {};

TEST_P(CliBadUsage, Exits2WithMessageAndUsage) {
  const RunResult run = run_handrig(GetParam().args);
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, StartsWith("handrig: " + GetParam().message + "\n"));
  EXPECT_THAT(run.err, HasSubstr("usage:"));
  EXPECT_EQ(run.out, "");
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadUsage,
    ::testing::Values(BadUsage{{"frobnicate"}, "unknown command \"frobnicate\""},
                      BadUsage{{"--frobnicate"}, "unknown option --frobnicate"},
                      BadUsage{{"deform", kJob}, "deform: missing --out OUT.obj"},
                      BadUsage{{"deform", "--out", "x.obj"}, "deform: missing JOB.json"},
                      BadUsage{{"deform", kJob, "--out"}, "--out needs a value"},
                      BadUsage{{"deform", kJob, "--out="}, "--out needs a value"},
                      BadUsage{{"deform", kJob, "--out", "a.obj", "--out", "b.obj"}, "--out is given twice"},
                      BadUsage{{"deform", kJob, "--out", "a.obj", "--degree", "1"}, "unknown option --degree"},
                      BadUsage{{"deform", kJob, "-o", "a.obj"}, "unknown option -o"},
                      BadUsage{{"deform", kJob, "other.json", "--out", "a.obj"},
                               "deform: unexpected argument other.json"},
                      BadUsage{{"deform", kJob, "--help=yes"}, "--help takes no value"}));

}  // namespace
}  // namespace handrig::cli_test
