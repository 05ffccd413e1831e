// `handrig RIG.json` where there is no display: it says so and renders what the editor would
// show to a PNG instead, telling where.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/image.h"
#include "support/rig_fixtures.h"
#include "support/temp_dir.h"

namespace handrig::ui_test {
namespace {

using ::testing::HasSubstr;

class StartWithoutDisplay : public testing::TempDirTest {};

TEST_F(StartWithoutDisplay, SaysSoAndRendersTheViewToAPngInTheTemporaryFolder) {
  const std::string command = "env -u DISPLAY -u WAYLAND_DISPLAY TMPDIR=" + dir_.string() + " " + HANDRIG_EXE + " " +
                              testing::kFingerRig + " --size 400x300 > " + path("out") + " 2> " + path("err");
  const int status = std::system(command.c_str());
  std::stringstream err;
  err << std::ifstream(path("err")).rdbuf();
  ASSERT_EQ(status, 0) << err.str();
  const std::string shot = path("handrig-finger.png");
  EXPECT_THAT(err.str(), HasSubstr("no display"));
  EXPECT_THAT(err.str(), HasSubstr(shot));
  const render::Image image = render::read_png(shot);
  EXPECT_EQ(image.width, 400);
  EXPECT_EQ(image.height, 300);
  // The finger fills the middle: its colour differs from the background's at the corner.
  const auto centre = image.at(200, 150), corner = image.at(2, 2);
  EXPECT_GT(std::abs(centre[0] - corner[0]) + std::abs(centre[1] - corner[1]) + std::abs(centre[2] - corner[2]), 60);
}

}  // namespace
}  // namespace handrig::ui_test
