// `handrig rom RIG.json`: every DOF of the finger turned through its limits, the faces turned over
// counted (none at rest), the worst steps listed and pictured.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "run_handrig.h"

namespace handrig::cli_test {
namespace {

using ::testing::HasSubstr;

const std::string kRig = source_path("tests/data/rigs/finger.rig.json");

TEST(CliRom, ListsEveryDofsWorstStepAndTheWorstStepsWithPictures) {
  const TempDir dir;
  const RunResult run = run_handrig({"rom", kRig, "--steps", "4", "--worst", "2", "--pictures", dir / "rom", "--size", "120x90"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("5 steps per DOF"));
  for (const char* dof : {"mcp.flex", "mcp.abduct", "pip.flex"}) EXPECT_THAT(run.out, HasSubstr(std::string("worst of ") + dof + ": ")) << dof;
  // The rest pose turns nothing over: a step at 0 degrees, where there is one, counts 0 faces.
  const std::regex at_rest(R"(at 0\.0 deg: ([0-9]+) of)");
  for (std::sregex_iterator m(run.out.begin(), run.out.end(), at_rest), end; m != end; ++m) EXPECT_EQ((*m)[1], "0");
  EXPECT_THAT(run.out, HasSubstr("worst steps:\n  1. "));
  EXPECT_THAT(run.out, HasSubstr("  2. "));
  int pictures = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "rom")) pictures += entry.path().extension() == ".png";
  EXPECT_EQ(pictures, 2);
}

TEST(CliRom, BadUsageExitsTwo) {
  EXPECT_EQ(run_handrig({"rom"}).status, 2);
  EXPECT_EQ(run_handrig({"rom", kRig, "--steps", "0"}).status, 2);
  EXPECT_EQ(run_handrig({"rom", source_path("tests/data/rigs/missing.rig.json")}).status, 1);
}

}  // namespace
}  // namespace handrig::cli_test
