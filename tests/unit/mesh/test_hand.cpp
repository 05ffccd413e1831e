// The procedural hand's skin: a closed, oriented, well-shaped 2-manifold of the documented size,
// cut flat at the wrist, with an adult hand's proportions; deterministic, and equal to the
// committed assets/hand.obj.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "default_hand.h"
#include "hand_measures.h"
#include "mesh/hand_generator.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_queries.h"

namespace handrig {
namespace {

using testing::default_hand;

const std::string kAsset = std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj";

// Each test generates the hand once (a few seconds) and shares it with the other tests of the
// same process (default_hand()); under ctest every test is a process of its own, so the checks
// are grouped into few tests.

TEST(Hand, IsAClosedCleanWellShapedSurfaceCutFlatAtTheWrist) {
  const Mesh& mesh = default_hand().mesh;
  // A closed, consistently oriented 2-manifold of genus 0 (one skin, no handles), outwards.
  EXPECT_EQ(testing::closed_manifold_problem(mesh), "");
  EXPECT_EQ(testing::euler_characteristic(mesh), 2);
  EXPECT_FALSE(mesh_self_intersects(mesh));
  // 99% of the triangles have all their angles above 20 degrees.
  std::size_t good = 0;
  for (std::size_t t = 0; t < mesh.face_count(); ++t) good += testing::smallest_angle_deg(mesh, t) > 20;
  EXPECT_GE(static_cast<double>(good), 0.99 * static_cast<double>(mesh.face_count()));
  EXPECT_GE(mesh.vertex_count(), 15000u);
  EXPECT_LE(mesh.vertex_count(), 40000u);
  EXPECT_TRUE(mesh.uvs.empty() && mesh.normals.empty());
  // An adult hand displaces roughly 300-500 ml of water; this one stops at the wrist crease.
  EXPECT_GT(enclosed_volume(mesh), 250);
  EXPECT_LT(enclosed_volume(mesh), 500);

  // The wrist is cut flat at y = 0 and closed:
  for (const glm::dvec3& p : mesh.positions) ASSERT_GE(p.y, 0);
  // The cap: triangles with all corners on y = 0, facing -y; its centroid is the origin.
  double area = 0;
  glm::dvec3 centroid;
  for (const auto& t : mesh.triangles) {
    const glm::dvec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    if (a.y != 0 || b.y != 0 || c.y != 0) continue;
    const glm::dvec3 n = glm::cross(b - a, c - a) * 0.5;
    EXPECT_LT(n.y, 0);
    area += glm::length(n);
    centroid += (a + b + c) * (glm::length(n) / 3);
  }
  centroid = centroid * (1.0 / area);
  // A wrist about 6 cm wide and 4 cm thick: an ellipse of ~17 cm^2.
  EXPECT_GT(area, 12);
  EXPECT_LT(area, 24);
  EXPECT_NEAR(centroid.x, 0, 0.3);
  EXPECT_NEAR(centroid.z, 0, 0.3);
}


/// The height of the web between two neighbouring fingers: rays cast down (-y) from y = 14
/// through the middle of the gap between their cross-sections at y = 12; the highest hit.
double web_height(const Mesh& mesh, double gap_lo, double gap_hi) {
  double best = -INFINITY;
  for (double z = -0.4; z <= 0.41; z += 0.2) {
    const auto hit = testing::ray_hit(mesh, {0.5 * (gap_lo + gap_hi), 14, z}, {0, -1, 0});
    if (hit) best = std::max(best, 14 - *hit);
  }
  return best;
}

TEST(Hand, HasTheProportionsOfAnAdultHand) {
  const Mesh& mesh = default_hand().mesh;
  // Hand length: wrist cut (y = 0) to the tip of the middle finger, the highest point.
  double length = 0;
  for (const glm::dvec3& p : mesh.positions) length = std::max(length, p.y);
  EXPECT_NEAR(length, 19, 1.9);

  // Breadth across the metacarpal heads: the widest cross-section of the palm (the loop around
  // x = 0; the thumb is a loop of its own there) between the little finger's and the middle
  // finger's knuckles.
  double breadth = 0;
  for (double y = 8.3; y <= 9.6; y += 0.1)
    for (const auto& loop : testing::cross_section_loops(mesh, 1, y)) {
      double lo = INFINITY, hi = -INFINITY;
      for (const glm::dvec3& p : loop) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
      if (lo < 0 && hi > 0) breadth = std::max(breadth, hi - lo);
    }
  EXPECT_NEAR(breadth, 8.5, 0.85);

  // At y = 12 the four fingers are separate, in order from the index to the little finger.
  auto loops = testing::cross_section_loops(mesh, 1, 12);
  ASSERT_EQ(loops.size(), 4u);
  std::vector<std::pair<double, double>> spans;
  for (const auto& loop : loops) {
    double lo = INFINITY, hi = -INFINITY;
    for (const glm::dvec3& p : loop) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
    spans.push_back({lo, hi});
  }
  std::sort(spans.begin(), spans.end());
  for (std::size_t i = 0; i + 1 < spans.size(); ++i) EXPECT_GT(spans[i + 1].first - spans[i].second, 0.2);
  // Middle finger: from the webs on either side of its base to its tip.
  const double web_index_middle = web_height(mesh, spans[0].second, spans[1].first);
  const double web_middle_ring = web_height(mesh, spans[1].second, spans[2].first);
  const double web_ring_pinky = web_height(mesh, spans[2].second, spans[3].first);
  EXPECT_NEAR(length - 0.5 * (web_index_middle + web_middle_ring), 8, 0.8);
  // The little finger starts lower.
  EXPECT_LT(web_ring_pinky, std::min(web_index_middle, web_middle_ring));

  // Relative lengths: the middle finger is the longest, ring and index about equal, the little
  // finger the shortest.
  const Hand& hand = default_hand();
  const auto joints = testing::joints_by_name(hand);
  // Each fingertip: the highest vertex among those nearest the finger's dip.
  const std::vector<std::string> fingers{"index", "middle", "ring", "pinky"};
  std::map<std::string, double> tip_y;
  for (const glm::dvec3& p : hand.mesh.positions) {
    std::string nearest;
    double best = INFINITY;
    for (const auto& f : fingers)
      if (double d = glm::distance(p, joints.at(f + "_dip").center); d < best) best = d, nearest = f;
    if (best < 3) tip_y[nearest] = std::max(tip_y[nearest], p.y);
  }
  EXPECT_GT(tip_y["middle"], tip_y["index"] + 0.5);
  EXPECT_GT(tip_y["middle"], tip_y["ring"] + 0.3);
  EXPECT_NEAR(tip_y["ring"], tip_y["index"], 1.0);
  EXPECT_LT(tip_y["pinky"], tip_y["index"] - 1.0);
  EXPECT_LT(tip_y["pinky"], tip_y["ring"] - 1.5);
}

TEST(Hand, IsDeterministicAndEqualsTheCommittedAsset) {
  // Same options, same mesh, bit for bit.
  const Hand again = make_hand();
  const Mesh& mesh = default_hand().mesh;
  ASSERT_EQ(again.mesh.vertex_count(), mesh.vertex_count());
  EXPECT_TRUE(again.mesh.positions == mesh.positions);
  EXPECT_TRUE(again.mesh.triangles == mesh.triangles);
  // assets/hand.obj is this mesh. Regenerate it with
  //   test_mesh --gtest_also_run_disabled_tests --gtest_filter=HandAsset.DISABLED_Write
  const Mesh asset = read_mesh(kAsset);
  ASSERT_EQ(asset.vertex_count(), mesh.vertex_count());
  double worst = 0;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) worst = std::max(worst, glm::distance(asset.positions[v], mesh.positions[v]));
  EXPECT_LE(worst, 1e-6);
  EXPECT_TRUE(asset.triangles == mesh.triangles);
  // It comes with the default skeleton.
  const auto joints = default_hand_joints();
  ASSERT_EQ(default_hand().joints.size(), joints.size());
  for (std::size_t i = 0; i < joints.size(); ++i) {
    EXPECT_EQ(default_hand().joints[i].name, joints[i].name);
    EXPECT_TRUE(default_hand().joints[i].center == joints[i].center);
  }
}

TEST(Hand, ResolutionOneReaches100kVerticesStillClosedAndClean) {
  const Hand fine = make_hand({.resolution = 1});
  const Mesh& mesh = fine.mesh;
  EXPECT_GE(mesh.vertex_count(), 100000u);
  // Every triangle of the default mesh split in four.
  EXPECT_EQ(mesh.face_count(), 4 * read_mesh(kAsset).face_count());
  EXPECT_EQ(testing::closed_manifold_problem(mesh), "");
  EXPECT_FALSE(mesh_self_intersects(mesh));
  std::size_t good = 0;
  for (std::size_t t = 0; t < mesh.face_count(); ++t) good += testing::smallest_angle_deg(mesh, t) > 20;
  EXPECT_GE(static_cast<double>(good), 0.99 * static_cast<double>(mesh.face_count()));
  EXPECT_NEAR(enclosed_volume(mesh), enclosed_volume(read_mesh(kAsset)), 0.01 * enclosed_volume(mesh));
}

TEST(Hand, RejectsResolutionsOutOfRange) {
  EXPECT_THROW(make_hand({.resolution = -1}), std::invalid_argument);
  EXPECT_THROW(make_hand({.resolution = 4}), std::invalid_argument);
}

TEST(HandAsset, DISABLED_Write) { write_mesh(kAsset, default_hand().mesh); }

}  // namespace
}  // namespace handrig
