// digit_gaps (src/rig/digit_gaps.cpp) against the definition, a scan of every other digit's skin
// vertex, on the bundled hand and on a hand whose vertices are one grid's corners (exact ties).
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/mesh_io.h"
#include "rig/digit_gap_layers.h"
#include "rig/hand_skeleton.h"

namespace handrig {
namespace {

const std::string kAssets = std::string(HANDRIG_SOURCE_DIR) + "/assets/";

/// The definition: the nearest other-digit vertex strictly within `cap`, ties to the lowest index.
void expect_definition(std::span<const glm::dvec3> x, const std::vector<int>& digit, double cap, const DigitGaps& gaps,
                       std::size_t stride) {
  std::size_t looked = 0, found = 0;
  for (std::size_t v = 0; v < x.size(); v += stride) {
    double best = cap;
    int across = -1;
    if (digit[v] >= 0)
      for (std::size_t u = 0; u < x.size(); ++u) {
        if (digit[u] < 0 || digit[u] == digit[v]) continue;
        const double d = glm::distance(x[v], x[u]);
        if (d < best) best = d, across = static_cast<int>(u);
      }
    ++looked;
    found += across >= 0;
    ASSERT_EQ(gaps.gap[v], best) << "vertex " << v;
    ASSERT_EQ(gaps.across[v], across) << "vertex " << v;
  }
  EXPECT_GT(found, looked / 20) << "too few vertices near another digit to test anything";
  EXPECT_LT(found, looked) << "every vertex near another digit: the cap is not tested";
}

TEST(DigitGaps, AreTheNearestOtherDigitsVertexOnTheBundledHand) {
  const Mesh mesh = read_mesh(kAssets + "hand.obj");
  const Skeleton skeleton = hand_skeleton(default_hand_joints());
  const std::vector<int> digit = vertex_digits(skeleton, bone_layout(mesh.positions, skeleton));
  for (const double cap : {0.6, 1.6}) {
    const DigitGaps gaps = digit_gaps(mesh.positions, digit, cap);
    expect_definition(mesh.positions, digit, cap, gaps, 7);
  }
}

TEST(DigitGaps, BreakTiesToTheLowestVertexOnAGrid) {
  // Two digits on the corners of a unit grid in a checkerboard along x and y (up to four vertices
  // of the other digit at exactly the nearest distance), a column of no digit, and a block of one
  // digit alone far away (nothing within the cap).
  std::vector<glm::dvec3> x;
  std::vector<int> digit;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 9; ++j)
      for (int k = 0; k < 7; ++k) {
        x.push_back({i, j, k});
        digit.push_back(i == 5 && j == 4 ? -1 : (i + j) % 2 + 3);
        x.push_back({i + 100, j, k});
        digit.push_back(3);
      }
  const DigitGaps gaps = digit_gaps(x, digit, 2.5);
  expect_definition(x, digit, 2.5, gaps, 1);
}

}  // namespace
}  // namespace handrig
