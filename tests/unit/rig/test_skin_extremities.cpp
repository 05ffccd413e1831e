// The skin's ends farthest from the wrist along the skin: a capsule from one cap has one, at the
// other cap; a sphere from its bottom has one, at its top; no sources, none.
#include <gtest/gtest.h>

#include <algorithm>

#include "mesh/primitives.h"
#include "rig/skin_extremities.h"

namespace handrig {
namespace {

/// The vertices of `mesh` at the lowest y (to a millionth of its height).
std::vector<int> lowest(const Mesh& mesh) {
  double lo = INFINITY, hi = -INFINITY;
  for (const glm::dvec3& p : mesh.positions) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
  std::vector<int> out;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    if (mesh.positions[v].y <= lo + 1e-6 * (hi - lo)) out.push_back(static_cast<int>(v));
  return out;
}

TEST(SkinExtremities, ACapsuleHasOneEndAtItsFarCap) {
  const Mesh capsule = make_capsule(1, 8, 8, 16, 24);
  double top = -INFINITY;
  for (const glm::dvec3& p : capsule.positions) top = std::max(top, p.y);
  const std::vector<int> ends = skin_extremities(capsule, lowest(capsule), 1.0);
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_DOUBLE_EQ(capsule.positions[ends[0]].y, top);
}

TEST(SkinExtremities, ASphereFromItsBottomEndsAtItsTop) {
  const Mesh sphere = make_uv_sphere(2, 12, 24);
  const std::vector<int> ends = skin_extremities(sphere, lowest(sphere), 0.5);
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_NEAR(sphere.positions[ends[0]].y, 2, 1e-9);
}

TEST(SkinExtremities, NoSourcesNoEnds) { EXPECT_TRUE(skin_extremities(make_uv_sphere(1, 6, 12), {}, 0.5).empty()); }

}  // namespace
}  // namespace handrig
