#pragma once
// GoogleTest expectations on points and vectors.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

namespace handrig::testing {

/// Each coordinate of `a` within `tolerance` of `b`'s.
inline void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

}  // namespace handrig::testing
