// The cross-section profile of a digit (rig/digit_profile.h) on a capsule, a finger with no knuckles.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/primitives.h"
#include "rig/digit_profile.h"

namespace handrig {
namespace {

TEST(DigitProfile, FollowsACapsulesAxisFromAnAslantFirstGuess) {
  // Radius 1 about the segment (0,0,0)-(0,8,0); the tip at the top pole.
  const Mesh capsule = make_capsule(1, 8, 8, 32, 48);
  DigitProbe probe;
  probe.tip = {0, 9, 0};
  probe.inward = glm::normalize(glm::dvec3{0.3, -1, 0.2});
  probe.back = {0, 0, 1};
  probe.radius = 1;
  probe.step = 0.1;
  probe.reach = 8;
  const std::vector<DigitSection> cuts = digit_profile(capsule, probe);
  ASSERT_EQ(cuts.size(), 80u);
  int checked = 0;
  for (const DigitSection& c : cuts) {
    if (c.s < 3 || c.s > 7.5) continue;  // the guess is put right within the first two radii
    SCOPED_TRACE(c.s);
    EXPECT_TRUE(c.in_digit);
    EXPECT_LT(std::hypot(c.centre.x, c.centre.z), 0.05);
    EXPECT_NEAR(c.centre.y, 9 - c.s, 0.1);
    EXPECT_GT(c.along.y, std::cos(3 * 3.14159265358979 / 180));
    EXPECT_NEAR(c.dorsal + c.palmar, 2, 0.02);
    EXPECT_NEAR(c.left + c.right, 2, 0.02);
    EXPECT_GT(glm::dot(c.back, glm::dvec3{0, 0, 1}), 0.99);
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

TEST(DigitProfile, NoCutsWithoutPositiveLengths) {
  DigitProbe probe;
  probe.tip = {0, 9, 0};
  probe.inward = {0, -1, 0};
  probe.back = {0, 0, 1};
  EXPECT_TRUE(digit_profile(make_capsule(1, 8, 4, 8, 16), probe).empty());
}

}  // namespace
}  // namespace handrig
