// The bent segments' volume change (quality/bent_volume.h) on a gridded box whose answer is known by
// hand, against the cut-out region's volume closed by fans (region_volume.h), which it replaced.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "mesh/mesh_queries.h"
#include "quality/bent_volume.h"
#include "quality/region_volume.h"
#include "rig/segment_volume.h"

namespace handrig::quality {
namespace {

/// The surface of the box [-2, 2] x [-1, 1] x [-1, 1] on a grid of spacing 0.5 (closed, shared
/// vertices, counter-clockwise seen from outside).
Mesh gridded_box() {
  Mesh m;
  std::map<std::array<int, 3>, int> index;
  const int n[3] = {8, 4, 4};
  const auto vertex = [&](std::array<int, 3> c) {
    const auto [it, added] = index.emplace(c, static_cast<int>(m.positions.size()));
    if (added) m.positions.push_back({0.5 * c[0] - 2, 0.5 * c[1] - 1, 0.5 * c[2] - 1});
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (const int side : {0, n[axis]}) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      for (int a = 0; a < n[u]; ++a)
        for (int b = 0; b < n[w]; ++b) {
          std::array<int, 3> c[4];
          for (int k = 0; k < 4; ++k) {
            c[k][axis] = side;
            c[k][u] = a + (k == 1 || k == 2);
            c[k][w] = b + (k >= 2);
          }
          std::array<int, 4> q{vertex(c[0]), vertex(c[1]), vertex(c[2]), vertex(c[3])};
          if (side == 0) std::swap(q[1], q[3]);  // outward on the low side too
          m.triangles.push_back({q[0], q[1], q[2]});
          m.triangles.push_back({q[0], q[2], q[3]});
        }
    }
  return m;
}

/// Bone 0 (along the x axis, from x = -2 to 0) owns the vertices at x <= 0, bone 1 (on to x = 2)
/// the rest: bone 0's region is the half box cut at x = 0.
BoneLayout halves(const Mesh& m) {
  BoneLayout b;
  b.segments = {{0, {-2, 0, 0}, {0, 0, 0}}, {1, {0, 0, 0}, {2, 0, 0}}};
  for (const glm::dvec3& p : m.positions) b.owner.push_back(p.x <= 0 ? 0 : 1);
  return b;
}

TEST(BentVolume, TheGriddedBoxAndItsHalf) {
  const Mesh m = gridded_box();
  EXPECT_NEAR(enclosed_volume(m, m.positions), 16.0, 1e-12);
  EXPECT_NEAR(region_volume(m, m.positions, halves(m), {0}), 8.0, 1e-12);
  // Swept to the bone's line: the whole box is both halves' (4 x 2 x 2); one half reaches halfway
  // along the edges that leave it (its faces' corners at x = 0 take their share of the faces
  // between x = 0 and 0.5): 2.25 x 2 x 2.
  EXPECT_NEAR(segments_rest_volume(m, halves(m), {0, 1}), 16.0, 1e-12);
  EXPECT_NEAR(segments_rest_volume(m, halves(m), {0}), 9.0, 1e-12);
}

TEST(BentVolume, AVolumeKeepingShearThatBendsTheCutChangesNothing) {
  // x -> x + |y| / 2 keeps every volume (affine with determinant 1 on each side of y = 0, a grid
  // line), and bends the half's cut at x = 0 into a ridge. The fan from the cut's centroid is not
  // that ridge: the region measure reads the made-up surface's swing as a change of the half's
  // volume, as the palm cut's fan did at an MCP bend (bent_volume.h).
  const Mesh m = gridded_box();
  const BoneLayout bones = halves(m);
  std::vector<glm::dvec3> sheared = m.positions;
  for (glm::dvec3& p : sheared) p.x += 0.5 * std::abs(p.y);
  EXPECT_NEAR(enclosed_volume(m, sheared), 16.0, 1e-12);
  const double fans = region_volume(m, sheared, bones, {0}) / 8.0 - 1;
  EXPECT_GT(std::abs(fans), 0.01) << "the fan over the bent cut: " << 100 * fans << "%";
  EXPECT_NEAR(bent_volume_change(m, sheared, bones, {0}), 0.0, 1e-12);
}

TEST(BentVolume, ARigidMotionChangesNothing) {
  const Mesh m = gridded_box();
  std::vector<glm::dvec3> moved = m.positions;
  const double c = std::cos(1.0), s = std::sin(1.0);
  for (glm::dvec3& p : moved) p = glm::dvec3(c * p.x - s * p.y, s * p.x + c * p.y, p.z) + glm::dvec3(3, -2, 5);
  EXPECT_NEAR(bent_volume_change(m, moved, halves(m), {0}), 0.0, 1e-12);
}

TEST(BentVolume, ALossIsItsShareOfTheSegmentsRestVolume) {
  // The end at x = -2 pushed in to x = -1.5: the skin loses 0.5 x 2 x 2 = 2 of the half's 9.
  const Mesh m = gridded_box();
  std::vector<glm::dvec3> pushed = m.positions;
  for (glm::dvec3& p : pushed)
    if (p.x == -2) p.x = -1.5;
  EXPECT_NEAR(bent_volume_change(m, pushed, halves(m), {0}), -2.0 / 9.0, 1e-12);
  EXPECT_EQ(bent_volume_change(m, pushed, halves(m), {7}), 0);  // no segment of that bone: nothing measured
}

}  // namespace
}  // namespace handrig::quality
