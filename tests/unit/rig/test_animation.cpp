// The animation file (src/rig/animation.h): round trip, sampling (linear, smooth, step, the ends
// hold), and every class of bad file named by file and JSON pointer.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dffd/error.h"
#include "rig/animation.h"
#include "rig/rig_file.h"
#include "support/rig_fixtures.h"

namespace handrig {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string with_tracks(const std::string& tracks, const std::string& fps = "24") {
  return R"({"format": "handrig-animation", "version": "1.0", "fps": )" + fps + R"(, "tracks": )" + tracks + "}";
}

const char* kGood = R"({"pip.flex": [{"time": 0, "angle": 0, "interpolation": "linear"},
                                     {"time": 1, "angle": 90, "interpolation": "smooth"},
                                     {"time": 2, "angle": 30, "interpolation": "step"},
                                     {"time": 3, "angle": 60}],
                        "mcp.abduct": [{"time": 0.5, "angle": -10}]})";

TEST(Animation, SamplesEachInterpolationAndHoldsTheEnds) {
  const Animation a = parse_animation(with_tracks(kGood), "a.json");
  ASSERT_EQ(a.tracks.size(), 2u);
  EXPECT_DOUBLE_EQ(a.fps, 24);
  EXPECT_DOUBLE_EQ(animation_duration(a), 3);
  const auto pip = [&](double t) { return sample_animation(a, t).at("pip").at("flex"); };
  EXPECT_DOUBLE_EQ(pip(-1), 0);      // before the first key
  EXPECT_DOUBLE_EQ(pip(0.25), 22.5);  // linear
  EXPECT_DOUBLE_EQ(pip(1.5), 60);     // smooth: halfway at the middle
  EXPECT_NEAR(pip(1.25), 90 - 60 * (0.25 * 0.25 * (3 - 0.5)), 1e-12);  // and eased
  EXPECT_DOUBLE_EQ(pip(2.9), 30);     // step holds the key
  EXPECT_DOUBLE_EQ(pip(3), 60);
  EXPECT_DOUBLE_EQ(pip(10), 60);      // after the last key
  EXPECT_DOUBLE_EQ(sample_animation(a, 0).at("mcp").at("abduct"), -10);  // one key holds everywhere
}

TEST(Animation, RoundTripsThroughText) {
  const Animation a = parse_animation(with_tracks(kGood), "a.json");
  EXPECT_EQ(parse_animation(animation_text(a), "b.json"), a);
  Animation b = a;
  b.rig = "finger.rig.json";
  EXPECT_EQ(parse_animation(animation_text(b), "c.json"), b);
}

struct BadAnimation {
  const char* name;
  std::string text;
  const char* pointer;
  const char* what;
};
void PrintTo(const BadAnimation& b, std::ostream* os) { *os << b.name; }

class AnimationErrors : public ::testing::TestWithParam<BadAnimation> {};

TEST_P(AnimationErrors, NameFilePointerAndProblem) {
  const BadAnimation& bad = GetParam();
  const LoadedRig finger = load_rig(testing::kFingerRig);
  try {
    parse_animation(bad.text, "walk.json", &finger.rig.skeleton);
    FAIL() << bad.name << " was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith(std::string("walk.json: ") + bad.pointer));
    EXPECT_THAT(e.what(), HasSubstr(bad.what));
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryClass, AnimationErrors,
    ::testing::Values(
        BadAnimation{"syntax", "{\"format\": ", "", "syntax error"},
        BadAnimation{"format", R"({"format": "handrig-pose", "version": "1.0"})", "/format", "not a handrig-animation file"},
        BadAnimation{"fps-missing", R"({"format": "handrig-animation", "version": "1.0", "tracks": {}})", "/fps", "required field is missing"},
        BadAnimation{"fps-zero", with_tracks("{}", "0"), "/fps: ", "fps must be positive"},
        BadAnimation{"tracks-array", with_tracks("[]"), "/tracks: ", "expected an object"},
        BadAnimation{"track-name", with_tracks(R"({"pip": [{"time": 0, "angle": 1}]})"), "/tracks/pip: ", "JOINT.DOF"},
        BadAnimation{"joint", with_tracks(R"({"dip.flex": [{"time": 0, "angle": 1}]})"), "/tracks/dip.flex: ", "no joint \"dip\""},
        BadAnimation{"dof", with_tracks(R"({"pip.bend": [{"time": 0, "angle": 1}]})"), "/tracks/pip.bend: ", "has no DOF \"bend\""},
        BadAnimation{"empty", with_tracks(R"({"pip.flex": []})"), "/tracks/pip.flex: ", "at least one key"},
        BadAnimation{"order", with_tracks(R"({"pip.flex": [{"time": 1, "angle": 1}, {"time": 1, "angle": 2}]})"),
                     "/tracks/pip.flex/1/time: ", "must increase"},
        BadAnimation{"angle", with_tracks(R"({"pip.flex": [{"time": 0}]})"), "/tracks/pip.flex/0/angle: ", "required field is missing"},
        BadAnimation{"angle-type", with_tracks(R"({"pip.flex": [{"time": 0, "angle": "90"}]})"), "/tracks/pip.flex/0/angle: ",
                     "expected a number"},
        BadAnimation{"interpolation", with_tracks(R"({"pip.flex": [{"time": 0, "angle": 1, "interpolation": "cubic"}]})"),
                     "/tracks/pip.flex/0/interpolation: ", "unknown interpolation \"cubic\""}));

}  // namespace
}  // namespace handrig
