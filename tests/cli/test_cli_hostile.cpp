// Hostile input on the command line (issue 17): exit status 1 and one message naming the file,
// never a crash or a hang.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "run_handrig.h"

namespace handrig::cli_test {
namespace {

using ::testing::HasSubstr;

TEST(CliHostile, AutorigNamesTheSkeletonFileThatDoesNotSitInTheMesh) {
  TempDir dir;
  std::string text = read_file(source_path("assets/hand.skeleton.json"));
  // The first joint centre's first coordinate, moved a million hand lengths away.
  const std::size_t at = text.find("\"center\"");
  const std::size_t open = text.find('[', at);
  text.replace(open + 1, text.find(',', open) - open - 1, "1e9");
  std::ofstream(dir / "far.skeleton.json") << text;
  const RunResult r = run_handrig({"autorig", source_path("assets/hand.obj"), "--skeleton", dir / "far.skeleton.json",
                                   "--out", dir / "rig.json"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(dir / "far.skeleton.json"));
  // The file's hand checks (exchange/hand_import) refuse it before the auto-rig's own check.
  EXPECT_THAT(r.err, HasSubstr("joint wrist: its centre lies outside the skin"));
}

TEST(CliHostile, AutorigRefusesAGlbThatIsAFifoBeforeTinygltfOpensIt) {
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "hand.glb").c_str(), 0600), 0);
  const RunResult r = run_handrig({"autorig", dir / "hand.glb", "--out", dir / "rig.json"});
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("hand.glb: is a FIFO"));
}

TEST(CliHostile, ValidateRefusesAFifoAndDevZeroAtOnce) {
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "x.rig.json").c_str(), 0600), 0);
  RunResult r = run_handrig({"validate", dir / "x.rig.json"});
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("x.rig.json: is a FIFO"));
  r = run_handrig({"validate", "/dev/zero"});
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("/dev/zero: is a device"));
}

}  // namespace
}  // namespace handrig::cli_test
