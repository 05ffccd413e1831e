// `handrig render RIG --animation A.json` and `--turntable`, run as a user runs them on the
// one-finger rig: each frame is the picture `handrig render` makes of the pose interpolated at
// that frame's time; movies come out of ffmpeg with every frame; bad usage and input are refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "png_file.h"
#include "progress_lines.h"
#include "run_handrig.h"

namespace handrig::cli_test {
namespace {

using ::testing::HasSubstr;

const std::string kRig = source_path("tests/data/rigs/finger.rig.json");

std::vector<unsigned char> pixels(const std::string& path) { return read_png(path).rgba; }

/// pip.flex from 0 to 60 degrees over one second, linearly; 4 frames a second: 5 frames, frame k
/// at 15 k degrees.
std::string write_animation(const TempDir& dir) {
  const std::string path = dir / "bend.anim.json";
  std::ofstream(path) << R"({"format": "handrig-animation", "version": "1.0", "fps": 4,
    "tracks": {"pip.flex": [{"time": 0, "angle": 0, "interpolation": "linear"}, {"time": 1, "angle": 60}]}})";
  return path;
}

TEST(CliRenderAnimation, EachFrameIsThePictureOfTheInterpolatedPose) {
  const TempDir dir;
  const RunResult run = run_handrig({"render", kRig, "--animation", write_animation(dir), "--size", "160x120", "--view", "side",
                                     "--out", dir / "frames/f%02d.png"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("rendered 5 frames 160x120 side view at 4 fps"));
  EXPECT_THAT(run.err, HasSubstr("] 5/5"));  // the progress bar
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(std::filesystem::exists(dir / ("frames/f0" + std::to_string(k) + ".png"))) << k;
  EXPECT_FALSE(std::filesystem::exists(dir / "frames/f05.png"));
  for (const int k : {1, 2, 4}) {
    const std::string single = dir / ("single" + std::to_string(k) + ".png");
    const RunResult one = run_handrig({"render", kRig, "--set", "pip.flex=" + std::to_string(15 * k), "--frame", "rest", "--size",
                                       "160x120", "--view", "side", "--out", single});
    ASSERT_EQ(one.status, 0) << one.err;
    const std::vector<unsigned char> frame = pixels(dir / ("frames/f0" + std::to_string(k) + ".png"));
    ASSERT_FALSE(frame.empty());
    EXPECT_TRUE(frame == pixels(single)) << "frame " << k << " differs from the picture of pip.flex=" << 15 * k;
  }
  EXPECT_FALSE(pixels(dir / "frames/f00.png") == pixels(dir / "frames/f04.png")) << "the finger did not move";
}

TEST(CliRenderAnimation, AMovieThroughFfmpegHoldsEveryFrame) {
  const TempDir dir;
  const RunResult run = run_handrig({"render", kRig, "--animation", write_animation(dir), "--turntable", "--size", "161x121",
                                     "--out", dir / "clip.mp4"});
  ASSERT_EQ(run.status, 0) << run.err;
  ASSERT_TRUE(std::filesystem::exists(dir / "clip.mp4"));
  // ffmpeg decodes it and counts the frames.
  const std::string count = dir / "count.txt";
  const std::string command = "ffmpeg -v error -i '" + dir / "clip.mp4" + "' -f null - -progress '" + count + "' > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::ifstream in(count);
  std::string line, frames;
  while (std::getline(in, line))
    if (line.rfind("frame=", 0) == 0) frames = line.substr(6);
  EXPECT_EQ(frames, "5");
}

TEST(CliRenderAnimation, ATurntableTurnsTheCameraOverItsFrames) {
  const TempDir dir;
  const RunResult run = run_handrig({"render", kRig, "--turntable", "--frames", "4", "--size", "96x96", "--out", dir / "t%d.png"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("rendered 4 frames"));
  const auto f0 = pixels(dir / "t0.png"), f1 = pixels(dir / "t1.png"), f2 = pixels(dir / "t2.png");
  ASSERT_FALSE(f0.empty());
  EXPECT_FALSE(f0 == f1);
  EXPECT_FALSE(f1 == f2);
  EXPECT_TRUE(std::filesystem::exists(dir / "t3.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "t4.png"));
}

/// stderr is a file here, not a terminal: the frames' bar writes whole lines, one each tenth of
/// the frames (frame 1, then 4, 8, ..., 40 of 40), no '\r'.
TEST(CliRenderAnimation, TheProgressBarIntoAFileWritesALineATenth) {
  const TempDir dir;
  const RunResult run = run_handrig({"render", kRig, "--turntable", "--frames", "40", "--size", "32x24", "--out", dir / "t%02d.png"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err.find('\r'), std::string::npos);
  const std::vector<ProgressLine> lines = progress_lines(run.err, "frames");
  expect_log_progress(lines);
  std::vector<long> done;
  for (const ProgressLine& l : lines) {
    EXPECT_EQ(l.total, 40);
    EXPECT_EQ(l.percent, l.done * 100 / 40);
    EXPECT_EQ(l.filled, l.done * 30 / 40);
    done.push_back(l.done);
  }
  EXPECT_EQ(done, (std::vector<long>{1, 4, 8, 12, 16, 20, 24, 28, 32, 36, 40}));
}

TEST(CliRenderAnimation, BadUsageAndInputAreRefused) {
  const TempDir dir;
  const std::string animation = write_animation(dir);
  RunResult run = run_handrig({"render", kRig, "--animation", animation, "--out", dir / "frame.png"});
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("pattern with %d"));
  run = run_handrig({"render", kRig, "--animation", animation, "--frames", "3", "--out", dir / "f%d.png"});
  EXPECT_EQ(run.status, 2);
  run = run_handrig({"render", kRig, "--turntable", "--fps", "0", "--out", dir / "f%d.png"});
  EXPECT_EQ(run.status, 2);
  run = run_handrig({"render", kRig, "--turntable", "--out", dir / "f%d%d.png"});
  EXPECT_EQ(run.status, 1);
  EXPECT_THAT(run.err, HasSubstr("one %d"));
  const std::string bad = dir / "bad.anim.json";
  std::ofstream(bad) << R"({"format": "handrig-animation", "version": "1.0", "fps": 4, "tracks": {"pip.bend": [{"time": 0, "angle": 0}]}})";
  run = run_handrig({"render", kRig, "--animation", bad, "--out", dir / "f%d.png"});
  EXPECT_EQ(run.status, 1);
  EXPECT_THAT(run.err, HasSubstr("/tracks/pip.bend"));
  EXPECT_FALSE(std::filesystem::exists(dir / "f0.png"));
}

}  // namespace
}  // namespace handrig::cli_test
