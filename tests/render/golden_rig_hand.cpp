// Golden images of the bundled hand (assets/hand.rig.json): at rest, a fist, and the rig overlay.
// Skipped while the asset does not exist; once it does, render them, look at them and bless:
//   HANDRIG_BLESS=1 HANDRIG_RENDER_DUMP_DIR=/tmp/hand build/tests/test_render --gtest_filter='HandGolden.*'
#include <gtest/gtest.h>

#include <filesystem>

#include "golden_cases.h"
#include "render/offscreen.h"
#include "render_support.h"
#include "rig_shots.h"

namespace handrig::render::testing {
namespace {

GoldenShot hand_shot(const PoseAngles& pose, const ui::RigLayers& layers, view::NamedView v, int width = 480) {
  const RigShot shot = shoot(load_test_rig(hand_rig_path()), pose, layers);
  return {shot.scene, framing(shot, v, 4.0 / 3), width, width * 3 / 4};
}

std::vector<GoldenCase> hand_cases() {
  return {
      {"rig_hand_rest", [] { return hand_shot({}, {}, view::NamedView::three_quarter); }},
      {"rig_hand_fist", [] { return hand_shot(hand_fist_pose(), {}, view::NamedView::three_quarter); }},
      {"rig_hand_overlay",
       [] { return hand_shot({}, {.controls = true, .wrinkles = true, .skeleton = true}, view::NamedView::back, 640); }},
  };
}

class HandGolden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(HandGolden, MatchesItsGoldenImage) {
  if (!std::filesystem::exists(hand_rig_path())) GTEST_SKIP() << hand_rig_path() << " does not exist yet";
  const GoldenShot shot = GetParam().make();
  OffscreenRenderer renderer;
  const Image image = renderer.render(shot.scene, shot.camera, shot.width, shot.height);
  EXPECT_TRUE(matches_golden(image, GetParam().name)) << renderer.description();
}

INSTANTIATE_TEST_SUITE_P(Render, HandGolden, ::testing::ValuesIn(hand_cases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& info) { return info.param.name; });

}  // namespace
}  // namespace handrig::render::testing
