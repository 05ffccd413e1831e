// `handrig render RIG.json ... --out SHOT.png`, run as a user runs it on the one-finger rig: the
// PNG has the asked size and shows the finger, EGL falls back to OSMesa, and bad arguments get
// the right exit status and a message that helps.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "png_file.h"
#include "run_handrig.h"

namespace handrig::cli_test {
namespace {

using ::testing::HasSubstr;

const std::string kRig = source_path("tests/data/rigs/finger.rig.json");

/// Pixels that look like skin: warm (red well above blue), unlike the blue-grey background.
std::size_t skin_pixels(const Png& png) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < png.rgba.size(); i += 4) n += png.rgba[i] > png.rgba[i + 2] + 40;
  return n;
}

/// Sets an environment variable for one test (ctest runs each test in its own process).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) { ::setenv(name, value, 1); }
  ~ScopedEnv() { ::unsetenv(name_); }

 private:
  const char* name_;
};

TEST(CliRender, WritesAPngOfTheAskedSizeShowingTheFinger) {
  const TempDir dir;
  const RunResult run = run_handrig({"render", kRig, "--set", "pip.flex=90", "--size", "320x240", "--view", "side",
                                     "--show", "skin,controls,wrinkles,skeleton", "--out", dir / "shot.png"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("rendered 320x240 side view"));
  EXPECT_THAT(run.out, HasSubstr("wrote " + dir / "shot.png"));
  const Png png = read_png(dir / "shot.png");
  ASSERT_EQ(png.width, 320);
  ASSERT_EQ(png.height, 240);
  EXPECT_GT(skin_pixels(png), 320u * 240 / 50) << "no skin in the picture";
}

TEST(CliRender, DefaultsTo800x600) {
  const TempDir dir;
  const RunResult run = run_handrig({"render", kRig, "--out", dir / "shot.png"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("rendered 800x600 three-quarter view"));
  const Png png = read_png(dir / "shot.png");
  EXPECT_EQ(png.width, 800);
  EXPECT_EQ(png.height, 600);
  EXPECT_GT(skin_pixels(png), 800u * 600 / 50);
}

TEST(CliRender, TheHeatMapReplacesTheSkinsColour) {
  const TempDir dir;
  ASSERT_EQ(run_handrig({"render", kRig, "--size", "200x300", "--view", "back", "--out", dir / "skin.png"}).status, 0);
  const RunResult run =
      run_handrig({"render", kRig, "--size", "200x300", "--view", "back", "--show", "heat:149", "--out", dir / "heat.png"});
  ASSERT_EQ(run.status, 0) << run.err;
  // The heat map colours the skin neutral grey outside the point's region: far fewer warm pixels.
  EXPECT_LT(skin_pixels(read_png(dir / "heat.png")) * 4, skin_pixels(read_png(dir / "skin.png")));
}

TEST(CliRender, FallsBackToOsMesaWhenEglIsMissing) {
  const ScopedEnv no_egl_vendor("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl_vendor.json");
  const ScopedEnv automatic("HANDRIG_GL_BACKEND", "auto");
  const TempDir dir;
  const RunResult run = run_handrig({"render", kRig, "--size", "64x48", "--out", dir / "shot.png"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("OSMesa"));
  EXPECT_EQ(read_png(dir / "shot.png").width, 64);
}

TEST(CliRender, NoWorkingBackendExitsOneWithTheReason) {
  const ScopedEnv no_egl_vendor("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl_vendor.json");
  const ScopedEnv egl_only("HANDRIG_GL_BACKEND", "egl");
  const TempDir dir;
  const RunResult run = run_handrig({"render", kRig, "--out", dir / "shot.png"});
  EXPECT_EQ(run.status, 1);
  EXPECT_THAT(run.err, ::testing::StartsWith("render: no EGL device"));
  EXPECT_THAT(run.err, HasSubstr("HANDRIG_GL_BACKEND=osmesa"));
}

TEST(CliRender, HeatOfAMissingControlPointExitsOne) {
  const TempDir dir;
  const RunResult run = run_handrig({"render", kRig, "--show", "skin,heat:77", "--out", dir / "shot.png"});
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, kRig + ": --show heat:77: the rig has no control point 77\n");
}

TEST(CliRender, BadUsageExitsTwoNamingTheValidChoices) {
  const TempDir dir;
  const std::string out = dir / "shot.png";
  const RunResult view = run_handrig({"render", kRig, "--view", "top", "--out", out});
  EXPECT_EQ(view.status, 2);
  EXPECT_THAT(view.err, HasSubstr("unknown view \"top\"; valid views: front, back, palm, side, three-quarter"));
  const RunResult show = run_handrig({"render", kRig, "--show", "skin,bones", "--out", out});
  EXPECT_EQ(show.status, 2);
  EXPECT_THAT(show.err,
              HasSubstr("unknown item \"bones\"; valid items: skin, wireframe, controls, wrinkles, skeleton, xray, heat:ID"));
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"render", kRig},
                                             {"render", "--out", out},
                                             {"render", kRig, kRig, "--out", out},
                                             {"render", kRig, "--out", dir / "shot.jpg"},
                                             {"render", kRig, "--size", "800", "--out", out},
                                             {"render", kRig, "--size", "0x600", "--out", out},
                                             {"render", kRig, "--size", "800x60000", "--out", out},
                                             {"render", kRig, "--show", "heat:", "--out", out},
                                             {"render", kRig, "--show", "heat:x1", "--out", out},
                                             {"render", kRig, "--set", "pip.flex", "--out", out},
                                             {"render", kRig, "--colour", "red", "--out", out}}) {
    const RunResult run = run_handrig(args);
    EXPECT_EQ(run.status, 2) << ::testing::PrintToString(args) << "\n" << run.err;
    EXPECT_THAT(run.err, HasSubstr("usage: handrig render")) << ::testing::PrintToString(args);
  }
}

TEST(CliRender, BadInputExitsOne) {
  const TempDir dir;
  const RunResult missing = run_handrig({"render", dir / "nope.rig.json", "--out", dir / "shot.png"});
  EXPECT_EQ(missing.status, 1);
  EXPECT_THAT(missing.err, HasSubstr("nope.rig.json"));
  const RunResult joint = run_handrig({"render", kRig, "--set", "dip.flex=10", "--out", dir / "shot.png"});
  EXPECT_EQ(joint.status, 1);
  EXPECT_THAT(joint.err, HasSubstr("dip"));
  const RunResult unwritable = run_handrig({"render", kRig, "--out", dir / "no/such/folder/shot.png"});
  EXPECT_EQ(unwritable.status, 1);
  EXPECT_THAT(unwritable.err, HasSubstr("no/such/folder/shot.png"));
}

TEST(CliRender, HelpDescribesTheLayers) {
  const RunResult run = run_handrig({"render", "--help"});
  EXPECT_EQ(run.status, 0);
  EXPECT_THAT(run.out, HasSubstr("heat:ID"));
  EXPECT_THAT(run.out, HasSubstr("three-quarter"));
  EXPECT_THAT(run_handrig({"--help"}).out, HasSubstr("handrig render RIG.json"));
}

}  // namespace
}  // namespace handrig::cli_test
