// IncrementalNormals: recomputing only where the skin moved gives the full recomputation's normals
// bit for bit, frame after frame, and touches only the moved region. No GL needed.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "mesh/primitives.h"
#include "render/vertex_normals.h"

namespace handrig::render {
namespace {

void expect_equal_to_full(std::span<const std::array<float, 3>> got, std::span<const glm::dvec3> positions,
                          std::span<const std::array<int, 3>> triangles) {
  const auto full = area_weighted_normals(positions, triangles);
  ASSERT_EQ(got.size(), full.size());
  for (std::size_t v = 0; v < full.size(); ++v) ASSERT_EQ(got[v], full[v]) << "vertex " << v;
}

TEST(IncrementalNormals, EqualsTheFullRecomputationWhereverTheSkinMoved) {
  const Mesh mesh = make_capsule(0.1, 0.8, 6, 40, 32);
  std::vector<glm::dvec3> p = mesh.positions;
  IncrementalNormals normals;
  expect_equal_to_full(normals.update(p, mesh.triangles), p, mesh.triangles);
  EXPECT_EQ(normals.recomputed(), p.size());

  // Nothing moved: nothing recomputed.
  expect_equal_to_full(normals.update(p, mesh.triangles), p, mesh.triangles);
  EXPECT_EQ(normals.recomputed(), 0u);

  // The tip moves: the highest twentieth of the vertices; only they and their ring of neighbours
  // are recomputed.
  std::vector<double> heights;
  for (const glm::dvec3& x : p) heights.push_back(x.y);
  std::sort(heights.begin(), heights.end());
  const double tip = heights[heights.size() * 19 / 20];
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.002);
  std::size_t moved = 0;
  for (int frame = 0; frame < 5; ++frame) {
    moved = 0;
    for (glm::dvec3& x : p)
      if (x.y > tip) x += glm::dvec3{g(rng), g(rng), g(rng)}, ++moved;
    expect_equal_to_full(normals.update(p, mesh.triangles), p, mesh.triangles);
    EXPECT_GE(normals.recomputed(), moved);
    EXPECT_LT(normals.recomputed(), p.size() / 4);
  }

  // Most of it moves: the whole-mesh pass, same normals.
  for (glm::dvec3& x : p) x += glm::dvec3{g(rng), g(rng), g(rng)};
  expect_equal_to_full(normals.update(p, mesh.triangles), p, mesh.triangles);
  EXPECT_EQ(normals.recomputed(), p.size());

  // A new topology (here: the triangles reversed) is recomputed in full.
  std::vector<std::array<int, 3>> reversed = mesh.triangles;
  for (auto& t : reversed) std::swap(t[1], t[2]);
  expect_equal_to_full(normals.update(p, reversed, true), p, reversed);
  EXPECT_EQ(normals.recomputed(), p.size());
}

}  // namespace
}  // namespace handrig::render

namespace handrig::render {
namespace {

TEST(IncrementalNormals, GivenTheMovedVerticesEqualsTheFullRecomputationAndListsWhatItRenormed) {
  const Mesh mesh = make_capsule(0.1, 0.8, 6, 40, 32);
  std::vector<glm::dvec3> p = mesh.positions;
  IncrementalNormals normals;
  normals.update(p, mesh.triangles);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 0.002);
  std::uniform_int_distribution<std::uint32_t> pick(0, static_cast<std::uint32_t>(p.size() - 1));
  for (int frame = 0; frame < 5; ++frame) {
    // Scattered vertices move (not a patch): each recomputed normal must still be the full one.
    std::vector<std::uint32_t> moved;
    for (int k = 0; k < 40; ++k) moved.push_back(pick(rng));
    std::sort(moved.begin(), moved.end());
    moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
    const auto before = area_weighted_normals(p, mesh.triangles);
    for (const std::uint32_t v : moved) p[v] += glm::dvec3{g(rng), g(rng), g(rng)};
    expect_equal_to_full(normals.update_at(p, mesh.triangles, moved), p, mesh.triangles);
    const auto renormed = normals.renormed();
    ASSERT_EQ(renormed.size(), normals.recomputed());
    EXPECT_TRUE(std::is_sorted(renormed.begin(), renormed.end()));
    EXPECT_LT(renormed.size(), p.size() / 4);
    // Every normal that changed is in the list.
    const auto after = area_weighted_normals(p, mesh.triangles);
    for (std::uint32_t v = 0; v < p.size(); ++v)
      if (after[v] != before[v]) {
        EXPECT_TRUE(std::binary_search(renormed.begin(), renormed.end(), v)) << "vertex " << v;
      }
  }
  // Most of it moves, said so: the whole-mesh pass, and an empty list (all of them).
  std::vector<std::uint32_t> all(p.size());
  for (std::uint32_t v = 0; v < p.size(); ++v) all[v] = v, p[v] += glm::dvec3{g(rng), g(rng), g(rng)};
  expect_equal_to_full(normals.update_at(p, mesh.triangles, all), p, mesh.triangles);
  EXPECT_EQ(normals.recomputed(), p.size());
  EXPECT_TRUE(normals.renormed().empty());
  // The moved list kept the comparison's copy in step: a plain update() now finds nothing moved.
  normals.update(p, mesh.triangles);
  EXPECT_EQ(normals.recomputed(), 0u);
}

}  // namespace
}  // namespace handrig::render
