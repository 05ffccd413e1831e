// SkinByOwner's ball queries against a scan of every vertex.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "rig/skin_by_owner.h"

namespace handrig {
namespace {

TEST(SkinByOwner, FindsWhatAScanOfEveryVertexFinds) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-1, 1);
  std::uniform_int_distribution<int> owner_of(-1, 4);
  const int n = 20000;
  std::vector<glm::dvec3> x(n);
  std::vector<int> owner(n);
  std::vector<char> which(n);
  for (int v = 0; v < n; ++v) {
    x[v] = {coord(rng), coord(rng), 0.3 * coord(rng)};
    owner[v] = owner_of(rng);
    which[v] = v % 7 != 0;
  }
  x[5] = x[6];  // two vertices at one place
  const SkinByOwner skin(x, owner, which, 5);
  std::size_t found_total = 0;
  for (int q = 0; q < 200; ++q) {
    const glm::dvec3 c{coord(rng), coord(rng), coord(rng)};
    const double r2 = q % 10 == 0 ? 4.0 : 0.05 * (q % 7 + 1) * 0.05;
    std::vector<char> owners(6, 0);
    for (int o = 0; o < 6; ++o) owners[o] = (q >> o) & 1 || o == q % 6;
    std::vector<int> found;
    skin.in_ball(c, r2, owners, found);
    std::sort(found.begin(), found.end());
    std::vector<int> expected;
    for (int v = 0; v < n; ++v)
      if (which[v] && owners[owner[v] + 1] && glm::dot(x[v] - c, x[v] - c) <= r2) expected.push_back(v);
    // Nothing in the ball is missed, each vertex is reported once, and anything else lies within
    // the widening of the radius.
    EXPECT_TRUE(std::includes(found.begin(), found.end(), expected.begin(), expected.end()));
    EXPECT_EQ(std::adjacent_find(found.begin(), found.end()), found.end());
    for (const int v : found) {
      EXPECT_TRUE(which[v] && owners[owner[v] + 1]);
      EXPECT_LE(glm::distance(x[v], c), std::sqrt(r2) * (1 + 1e-8));
    }
    found_total += expected.size();
  }
  EXPECT_GT(found_total, 1000u);
}

}  // namespace
}  // namespace handrig
