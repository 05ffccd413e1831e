// GroupedDeformer (grouped_deformer.h) against Deformer::deform on random vertices in a jittered
// lattice of control points moving in three rigid groups, with an inflation point and a weighted
// point (so rows with one and with several weighted neighbours are there), at degrees 1 and 3;
// the inference of group motions from a ControlPose and its refusal of a point moved alone; local
// updates after random edits equal a fresh freeze bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <stdexcept>

#include "dffd/deformer.h"
#include "dffd/error.h"
#include "dffd/grouped_deformer.h"
#include "support/point_sets.h"

namespace handrig {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dmat3 rotation(const glm::dvec3& axis, double degrees) {
  const glm::dvec3 a = glm::normalize(axis);
  const double r = degrees * kPi / 180, c = std::cos(r), s = std::sin(r);
  const glm::dmat3 K(0, a.z, -a.y, -a.z, 0, a.x, a.y, -a.x, 0);  // columns: K v = a x v
  return glm::dmat3(1.0) + s * K + (1 - c) * (K * K);
}

struct Scene {
  std::vector<glm::dvec3> vertices = testing::uniform_points(3000, 31);
  std::vector<ControlPoint> controls = [] {
    auto p = testing::jittered_grid(216, 0.2, 32);
    for (auto& x : p) x = x * 1.2 - glm::dvec3{0.1, 0.1, 0.1};
    auto c = testing::as_controls(p);
    c[100].kind = PointKind::Inflation;  // weight varies with the pose
    c[101].kind = PointKind::Inflation;
    c[150].weight = 2.0;  // a fixed weight other than 1
    return c;
  }();
  // Group 0: y < 0.35 (still); 1: 0.35 <= y < 0.7 (turns about x); 2: above (turns further, about x and z).
  std::vector<int> groups = [this] {
    std::vector<int> g;
    for (const ControlPoint& c : controls) g.push_back(c.rest.y < 0.35 ? 0 : c.rest.y < 0.7 ? 1 : 2);
    return g;
  }();
  std::vector<GroupMotion> motions() const {
    const glm::dvec3 c1{0.5, 0.35, 0.5}, c2{0.5, 0.7, 0.5};
    const glm::dmat3 R1 = rotation({1, 0, 0}, 40), R2 = R1 * rotation({1, 0, 0.3}, 55);
    GroupMotion m1{R1, c1 - R1 * c1};
    // The second about c2 carried by the first.
    const GroupMotion m2{R2, R1 * c2 + m1.translation - R2 * c2};
    return {GroupMotion{}, m1, m2};
  }
  ControlPose pose(const std::vector<GroupMotion>& m, std::vector<double> weights) const {
    ControlPose p;
    for (std::size_t k = 0; k < controls.size(); ++k) {
      const GroupMotion& g = m[groups[k]];
      p.positions.push_back(g.rotation * controls[k].rest + g.translation);
      p.jacobians.push_back(g.rotation);
    }
    p.weights = std::move(weights);
    return p;
  }
  std::vector<double> weights(double inflation) const {
    std::vector<double> w;
    for (const ControlPoint& c : controls) w.push_back(c.kind == PointKind::Inflation ? inflation : c.weight);
    return w;
  }
};

double max_distance(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  double worst = 0;
  for (std::size_t v = 0; v < a.size(); ++v) worst = std::max(worst, glm::distance(a[v], b[v]));
  return worst;
}

void expect_agrees(int degree) {
  const Scene s;
  DffdOptions options;
  options.degree = degree;
  const Deformer d(s.vertices, s.controls, options);
  const GroupedDeformer g(d, s.groups, 3);
  const GroupedRowCounts& n = g.counts();
  EXPECT_EQ(n.grouped + n.weighted + n.generic + n.fixed, s.vertices.size());
  EXPECT_GT(n.weighted, 0u);
  EXPECT_GT(n.generic, 0u);
  EXPECT_GT(n.grouped, n.weighted);
  for (const double inflation : {1.0, 2.5, 0.6}) {
    const auto motions = s.motions();
    const auto weights = s.weights(inflation);
    std::vector<glm::dvec3> out(s.vertices.size());
    g.deform(d, motions, weights, out);
    const std::vector<glm::dvec3> expected = d.deform(s.pose(motions, weights));
    // Both in float against the same rows: a few 2^-24 of the unit box's motions.
    EXPECT_LT(max_distance(out, expected), 1e-6) << "degree " << degree << ", inflation weight " << inflation;
    // Generic rows come from the Deformer's own double path: equal to the reference to ~1e-12.
    const std::vector<glm::dvec3> reference = d.deform_reference(s.pose(motions, weights));
    EXPECT_LT(max_distance(out, reference), 1e-6);
  }
}

TEST(GroupedDeformer, AgreesWithDeformerAtDegree3) { expect_agrees(3); }
TEST(GroupedDeformer, AgreesWithDeformerAtDegree1) { expect_agrees(1); }

TEST(GroupedDeformer, RestPoseIsExactOnRowsWithoutWeights) {
  const Scene s;
  const Deformer d(s.vertices, s.controls);
  const GroupedDeformer g(d, s.groups, 3);
  std::vector<glm::dvec3> out(s.vertices.size());
  g.deform(d, std::vector<GroupMotion>(3), s.weights(1.0), out);
  const std::vector<glm::dvec3> expected = d.deform(s.pose(std::vector<GroupMotion>(3), s.weights(1.0)));
  int exact = 0;
  for (std::size_t v = 0; v < out.size(); ++v) {
    bool weighted = false;
    for (const NeighborWeight& e : d.row(static_cast<int>(v))) weighted = weighted || d.weighted_node(e.id);
    if (weighted) continue;
    EXPECT_EQ(out[v], s.vertices[v]) << "vertex " << v;
    ++exact;
  }
  EXPECT_GT(exact, 1000);
  EXPECT_LT(max_distance(out, expected), 1e-6);
}

TEST(GroupedDeformer, InfersGroupMotionsFromARigidPose) {
  const Scene s;
  const Deformer d(s.vertices, s.controls);
  const GroupedDeformer g(d, s.groups, 3);
  const auto motions = s.motions();
  const ControlPose pose = s.pose(motions, s.weights(1.7));
  const auto found = g.motions_of(d, pose);
  ASSERT_TRUE(found);
  for (int b = 0; b < 3; ++b) {
    EXPECT_EQ((*found)[b].rotation, motions[b].rotation);
    EXPECT_LT(glm::distance((*found)[b].translation, motions[b].translation), 1e-12);
  }
  std::vector<glm::dvec3> out(s.vertices.size());
  EXPECT_TRUE(g.deform(d, pose, out));
  EXPECT_LT(max_distance(out, d.deform(pose)), 2e-6);
}

TEST(GroupedDeformer, APointMovedAloneFallsBackToTheDeformer) {
  const Scene s;
  const Deformer d(s.vertices, s.controls);
  const GroupedDeformer g(d, s.groups, 3);
  ControlPose pose = s.pose(s.motions(), s.weights(1.0));
  pose.positions[40] += glm::dvec3{0, 0.05, 0};  // dragged on its own
  EXPECT_FALSE(g.motions_of(d, pose));
  std::vector<glm::dvec3> out(s.vertices.size());
  EXPECT_FALSE(g.deform(d, pose, out));
  EXPECT_EQ(out, d.deform(pose));
  ControlPose estimated = s.pose(s.motions(), {});
  estimated.jacobians[7].reset();  // a Jacobian left to the estimate
  EXPECT_FALSE(g.motions_of(d, estimated));
}

TEST(GroupedDeformer, AWeightWhereTheFreezeSawNoneTakesTheDeformersPath) {
  const Scene s;
  const Deformer d(s.vertices, s.controls);
  const GroupedDeformer g(d, s.groups, 3);
  std::vector<double> weights = s.weights(1.0);
  weights[20] = 3.0;  // a standard point of weight 1 at the freeze
  std::vector<glm::dvec3> out(s.vertices.size());
  g.deform(d, s.motions(), weights, out);
  EXPECT_EQ(out, d.deform(s.pose(s.motions(), weights)));
}

TEST(GroupedDeformer, RejectsBadGroupsAndSizes) {
  const Scene s;
  const Deformer d(s.vertices, s.controls);
  EXPECT_THROW(GroupedDeformer(d, std::vector<int>(5, 0), 1), std::invalid_argument);
  std::vector<int> groups = s.groups;
  groups[3] = 3;
  EXPECT_THROW(GroupedDeformer(d, groups, 3), std::invalid_argument);
  const GroupedDeformer g(d, s.groups, 3);
  std::vector<glm::dvec3> out(s.vertices.size());
  EXPECT_THROW(g.deform(d, std::vector<GroupMotion>(2), {}, out), InputError);
  std::vector<double> weights = s.weights(1.0);
  weights[100] = -1;
  EXPECT_THROW(g.deform(d, s.motions(), weights, out), InputError);
  EXPECT_GT(g.bytes(), s.vertices.size() * sizeof(glm::dvec3));
}

// Random local edits (moves, inserts, removals, weight changes, groups renumbered or a point put in
// a group of its own), each followed by update(): the grouped state equals a fresh freeze of the
// edited Deformer, and its skin that freeze's bit for bit and the Deformer's to float rounding.
void expect_updates_equal_fresh_freezes(int degree) {
  const Scene s;
  DffdOptions options;
  options.degree = degree;
  options.threads = 1;
  Deformer d(s.vertices, s.controls, options);
  std::vector<int> groups = s.groups;
  int count = 3;
  GroupedDeformer g(d, groups, count);
  std::mt19937 rng(20261217 + degree);
  const auto real = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  // A control point well inside the mesh's box, so that no edit moves the cage.
  const auto interior = [&] {
    for (;;) {
      const int k = pick(0, static_cast<int>(d.control_count()) - 1);
      const glm::dvec3 p = d.controls()[k].rest;
      if (glm::all(glm::greaterThan(p, glm::dvec3(0.1))) && glm::all(glm::lessThan(p, glm::dvec3(0.9)))) return k;
    }
  };
  int local = 0, anew = 0;
  for (int step = 0; step < 36; ++step) {
    const int cage = d.cage_count();
    std::vector<int> node_of_old(d.nodes().size());
    std::iota(node_of_old.begin(), node_of_old.end(), 0);
    EditStats stats;
    switch (step % 6) {
      case 0:
      case 1: {
        const int k = interior();
        stats = d.move_control_point(k, d.controls()[k].rest + glm::dvec3{real(-0.04, 0.04), real(-0.04, 0.04), real(-0.04, 0.04)});
        break;
      }
      case 2: {
        stats = d.insert_control_point({{real(0.15, 0.85), real(0.15, 0.85), real(0.15, 0.85)}});
        groups.push_back(pick(0, count - 1));
        break;
      }
      case 3: {
        const int k = interior();
        stats = d.remove_control_point(k);
        node_of_old[cage + k] = -1;
        for (std::size_t j = cage + k + 1; j < node_of_old.size(); ++j) node_of_old[j] = static_cast<int>(j) - 1;
        groups.erase(groups.begin() + k);
        break;
      }
      case 4: {
        const int k = interior();
        stats = d.set_control_point_weight(k, PointKind::Standard, d.controls()[k].weight == 1.0 ? 2.5 : 1.0);
        break;
      }
      default:
        if (step % 12 == 5) {
          for (int& b : groups) b = b == 1 ? 2 : b == 2 ? 1 : b;  // renumbered: the same groups
        } else {
          groups[interior()] = count++;  // a point in a group of its own
        }
    }
    ASSERT_FALSE(stats.full) << "step " << step;
    const bool all = g.update(d, groups, count, node_of_old, stats.previous.vertices);
    all ? ++anew : ++local;
    const GroupedDeformer fresh(d, groups, count);
    ASSERT_TRUE(g == fresh) << "step " << step;
    std::vector<GroupMotion> motions(count);
    for (int b = 0; b < count; ++b) motions[b] = s.motions()[b % 3];
    std::vector<glm::dvec3> out(s.vertices.size()), expected(s.vertices.size());
    g.deform(d, motions, {}, out);
    fresh.deform(d, motions, {}, expected);
    ASSERT_EQ(std::memcmp(out.data(), expected.data(), out.size() * sizeof(glm::dvec3)), 0) << "step " << step;
    ControlPose pose;
    for (std::size_t k = 0; k < d.control_count(); ++k) {
      const GroupMotion& m = motions[groups[k]];
      pose.positions.push_back(m.rotation * d.controls()[k].rest + m.translation);
      pose.jacobians.push_back(m.rotation);
    }
    EXPECT_LT(max_distance(out, d.deform(pose)), 1e-6) << "step " << step;
  }
  EXPECT_EQ(anew, 3);  // the points put in groups of their own
  EXPECT_EQ(local, 33);
}

TEST(GroupedDeformer, LocalUpdatesEqualAFreshFreezeAtDegree3) { expect_updates_equal_fresh_freezes(3); }
TEST(GroupedDeformer, LocalUpdatesEqualAFreshFreezeAtDegree1) { expect_updates_equal_fresh_freezes(1); }

TEST(GroupedDeformer, RejectsBadUpdates) {
  const Scene s;
  const Deformer d(s.vertices, s.controls);
  GroupedDeformer g(d, s.groups, 3);
  std::vector<int> same(d.nodes().size());
  std::iota(same.begin(), same.end(), 0);
  EXPECT_THROW(g.update(d, s.groups, 3, std::vector<int>(same.size() + 1, 0), {}), std::invalid_argument);
  EXPECT_THROW(g.update(d, s.groups, 3, same, std::vector<int>{5, 3}), std::invalid_argument);
  std::vector<int> far = same;
  far[9] = static_cast<int>(same.size());
  EXPECT_THROW(g.update(d, s.groups, 3, far, {}), std::invalid_argument);
  EXPECT_THROW(g.update(d, std::vector<int>(4, 0), 3, same, {}), std::invalid_argument);
  EXPECT_TRUE(g == GroupedDeformer(d, s.groups, 3));  // a refused update changed nothing
  EXPECT_FALSE(g.update(d, s.groups, 3, same, {}));
  EXPECT_TRUE(g == GroupedDeformer(d, s.groups, 3));
}

}  // namespace
}  // namespace handrig
