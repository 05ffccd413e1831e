// Every registered golden case (golden_cases.h) rendered on the test's backend and compared with
// its golden PNG within the tolerance; a second rendering in the same context is identical.
#include <gtest/gtest.h>

#include "golden_cases.h"
#include "render/offscreen.h"
#include "render_support.h"

namespace handrig::render::testing {
namespace {

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesItsGoldenImage) {
  const GoldenShot shot = GetParam().make();
  OffscreenRenderer renderer;
  const Image first = renderer.render(shot.scene, shot.camera, shot.width, shot.height);
  EXPECT_TRUE(matches_golden(first, GetParam().name)) << renderer.description();
  const Image second = renderer.render(shot.scene, shot.camera, shot.width, shot.height);
  EXPECT_EQ(first.rgba, second.rgba) << "rendering the same scene twice gave different pixels";
}

INSTANTIATE_TEST_SUITE_P(Render, Golden, ::testing::ValuesIn(golden_cases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& info) { return info.param.name; });

}  // namespace
}  // namespace handrig::render::testing
