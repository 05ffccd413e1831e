// Deformation: identity and affine reproduction, Farin's cubic against CGAL, constraints, weights,
// and the precomputed fast path against the term-by-term sum.
#include <gtest/gtest.h>

#include <random>

#include <glm/gtc/matrix_access.hpp>

#include "dffd/deformer.h"
#include "dffd/error.h"
#include "support/cgal_reference.h"
#include "support/point_sets.h"

namespace handrig {
namespace {

// Control points: a jittered 5x5x5 lattice over [-0.1, 1.1]^3; mesh vertices: random in [0, 1]^3.
struct Scene {
  std::vector<glm::dvec3> vertices = testing::uniform_points(3000, 11);
  std::vector<ControlPoint> controls = [] {
    auto p = testing::jittered_grid(125, 0.2, 12);
    for (auto& x : p) x = x * 1.2 - glm::dvec3{0.1, 0.1, 0.1};
    return testing::as_controls(p);
  }();
};

glm::dmat3 random_matrix(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  glm::dmat3 m;
  for (int i = 0; i < 9; ++i) m[i % 3][i / 3] += u(rng);  // row by row
  return m;
}

ControlPose affine_pose(const std::vector<ControlPoint>& controls, const glm::dmat3& A, const glm::dvec3& t) {
  ControlPose pose;
  for (const auto& c : controls) {
    pose.positions.push_back(A * c.rest + t);
    pose.jacobians.push_back(A);
  }
  return pose;
}

double max_error(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, glm::distance(a[i], b[i]));
  return worst;
}

TEST(Deform, IdentityAndAffineAreReproducedByBothDegrees) {
  Scene s;
  std::mt19937_64 rng(1);
  // Double coefficients: to rounding. Single ones (degree 3): 2^-24 of the motion (deformer.h),
  // here about 2.4 of the scene's ~1.7: 1e-6 of it leaves a factor 4 of room.
  for (auto [degree, exact] : {std::pair{1, true}, {3, true}, {3, false}}) {
    Deformer d(s.vertices, s.controls, {.degree = degree, .cage = {.enabled = false}, .double_coefficients = exact});
    const auto identity = d.deform(affine_pose(s.controls, glm::dmat3(1.0), {}));
    EXPECT_LE(max_error(identity, s.vertices), 1e-12) << "degree " << degree;
    const glm::dmat3 A = random_matrix(rng, 0.5);
    const glm::dvec3 t{0.3, -1.2, 2.0};
    const auto moved = d.deform(affine_pose(s.controls, A, t));
    std::vector<glm::dvec3> expected;
    for (const auto& x : s.vertices) expected.push_back(A * x + t);
    EXPECT_LE(max_error(moved, expected), exact ? 1e-11 : 1e-6) << "degree " << degree << " double " << exact;
  }
}

TEST(Deform, CubicMatchesCgalFarinPerCoordinate) {
  Scene s;
  Deformer d(s.vertices, s.controls, {.degree = 3, .cage = {.enabled = false}, .double_coefficients = true});
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0.0, 0.05);
  ControlPose pose;
  for (const auto& c : s.controls) {
    pose.positions.push_back(c.rest + glm::dvec3{g(rng), g(rng), g(rng)});
    pose.jacobians.push_back(random_matrix(rng, 0.4));
  }
  const auto ours = d.deform(pose);
  const auto nodes = d.nodes();
  std::vector<double> f(nodes.size());
  std::vector<glm::dvec3> grad(nodes.size());
  for (int v = 0; v < static_cast<int>(s.vertices.size()); v += 7) {
    if (d.binding(v) != VertexBinding::Free) continue;
    for (int axis = 0; axis < 3; ++axis) {
      for (std::size_t k = 0; k < s.controls.size(); ++k) {
        f[d.node_of_control(k)] = pose.positions[k][axis];
        const glm::dmat3& J = *pose.jacobians[k];
        grad[d.node_of_control(k)] = glm::row(J, axis);
      }
      const double ref = testing::cgal_farin(d.row(v), nodes, f, grad);
      EXPECT_NEAR(ours[v][axis], ref, 1e-10) << "vertex " << v << " axis " << axis;
    }
  }
}

TEST(Deform, FastPathEqualsTheBernsteinSumWithWeightsAndJacobians) {
  Scene s;
  s.controls[40].kind = PointKind::Inflation;
  s.controls[40].weight = 1.5;
  s.controls[41].weight = 2.0;  // neighbours of both: the general path
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.05);
  for (int degree : {1, 3}) {
    for (bool cage : {false, true}) {
      Deformer d(s.vertices, s.controls, {.degree = degree, .cage = {.enabled = cage}, .double_coefficients = true});
      ControlPose pose;
      for (const auto& c : s.controls) {
        pose.positions.push_back(c.rest + glm::dvec3{g(rng), g(rng), g(rng)});
        pose.jacobians.push_back(random_matrix(rng, 0.3));
      }
      for (double w : {1.0, 0.5, 3.0, 7.5}) {
        pose.weights.assign(s.controls.size(), 1.0);
        pose.weights[40] = w;
        pose.weights[41] = 2.0;
        EXPECT_LE(max_error(d.deform(pose), d.deform_reference(pose)), 1e-9) << degree << cage << w;
      }
      pose.weights[7] = 1.7;  // a point frozen as unweighted gets a weight: everything general
      EXPECT_LE(max_error(d.deform(pose), d.deform_reference(pose)), 1e-9) << degree << cage;
    }
  }
}

TEST(Deform, ConstraintVerticesFollowTheirPointExactly) {
  Scene s;
  for (int v : {5, 77, 901}) {
    ControlPoint c{s.vertices[v], PointKind::Constraint, 1.0, v};
    s.controls.push_back(c);
  }
  for (int degree : {1, 3}) {
    Deformer d(s.vertices, s.controls, {.degree = degree});
    std::mt19937_64 rng(4);
    std::normal_distribution<double> g(0.0, 0.1);
    ControlPose pose;
    for (const auto& c : s.controls) pose.positions.push_back(c.rest + glm::dvec3{g(rng), g(rng), g(rng)});
    const auto out = d.deform(pose);
    const std::size_t n = s.controls.size();
    EXPECT_EQ(out[5], pose.positions[n - 3]);
    EXPECT_EQ(out[77], pose.positions[n - 2]);
    EXPECT_EQ(out[901], pose.positions[n - 1]);
    EXPECT_EQ(d.binding(77), VertexBinding::Constraint);
  }
}

TEST(Deform, MovingOnePointChangesExactlyItsRegion) {
  Scene s;
  for (int degree : {1, 3}) {
    Deformer d(s.vertices, s.controls, {.degree = degree});
    const ControlPose rest = affine_pose(s.controls, glm::dmat3(1.0), {});
    const auto before = d.deform(rest);
    const int k = 62;  // an interior lattice point
    ControlPose moved = rest;
    moved.positions[k] += glm::dvec3{0.05, -0.02, 0.03};
    const auto after = d.deform(moved);
    std::vector<double> u(s.vertices.size(), 0.0);
    const auto region = d.region_of_influence(k);
    ASSERT_FALSE(region.empty());
    for (const auto& r : region) u[r.vertex] = r.u;
    for (std::size_t v = 0; v < s.vertices.size(); ++v) {
      const bool changed = !(after[v] == before[v]);
      if (u[v] == 0) {
        EXPECT_FALSE(changed) << "vertex " << v << " is outside the region but moved";
      } else if (u[v] > 1e-12) {
        EXPECT_TRUE(changed) << "vertex " << v << " is in the region but did not move";
      }
    }
  }
}

TEST(Deform, ARaisedWeightPullsItsRegionTowardsThePointAndNothingElse) {
  Scene s;
  const int k = 62;
  s.controls[k].kind = PointKind::Inflation;
  for (int degree : {1, 3}) {
    Deformer d(s.vertices, s.controls, {.degree = degree});
    ControlPose pose = affine_pose(s.controls, glm::dmat3(1.0), {});
    pose.weights.assign(s.controls.size(), 1.0);
    pose.weights[k] = 4.0;
    const auto out = d.deform(pose);
    std::vector<double> u(s.vertices.size(), 0.0);
    for (const auto& r : d.region_of_influence(k)) u[r.vertex] = r.u;
    const glm::dvec3 p = s.controls[k].rest;
    for (std::size_t v = 0; v < s.vertices.size(); ++v) {
      if (u[v] > 1e-12) {
        EXPECT_LT(glm::distance(out[v], p), glm::distance(s.vertices[v], p)) << v;
      } else if (u[v] == 0) {
        EXPECT_LE(glm::distance(out[v], s.vertices[v]), 1e-12) << v;
      }
    }
  }
}

TEST(Deform, EstimatedJacobiansRecoverAnAffineMotion) {
  Scene s;
  std::mt19937_64 rng(5);
  const glm::dmat3 A = random_matrix(rng, 0.3);
  Deformer d(s.vertices, s.controls, {.degree = 3, .cage = {.enabled = false}, .double_coefficients = true});
  ControlPose pose = affine_pose(s.controls, A, {1, 2, 3});
  const auto J = d.estimate_jacobians(pose.positions);
  for (const auto& j : J)
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(j[c][r], A[c][r], 1e-9);
  pose.jacobians.clear();  // estimated inside deform: still reproduces the affine map
  std::vector<glm::dvec3> expected;
  for (const auto& x : s.vertices) expected.push_back(A * x + glm::dvec3{1, 2, 3});
  EXPECT_LE(max_error(d.deform(pose), expected), 1e-9);
}

TEST(Deform, OutsideVerticesStayWhenTheCageIsOff) {
  Scene s;
  s.vertices.push_back({5, 5, 5});
  Deformer d(s.vertices, s.controls, {.degree = 3, .cage = {.enabled = false}});
  const int v = static_cast<int>(s.vertices.size()) - 1;
  EXPECT_EQ(d.binding(v), VertexBinding::Outside);
  EXPECT_TRUE(d.row(v).empty());
  const auto out = d.deform(affine_pose(s.controls, glm::dmat3(1.0), {1, 0, 0}));
  EXPECT_EQ(out[v], s.vertices[v]);
}

TEST(Deform, TheCageMakesEveryVertexInteriorAndStaysPut) {
  Scene s;
  s.vertices.push_back({5, 5, 5});
  Deformer d(s.vertices, s.controls, {.degree = 3});
  EXPECT_EQ(d.cage_count(), 8);
  for (std::size_t v = 0; v < s.vertices.size(); ++v) EXPECT_EQ(d.binding(v), VertexBinding::Free);
  // Moving every control point far: vertices near the cage barely move, the cage holds.
  const auto out = d.deform(affine_pose(s.controls, glm::dmat3(1.0), {0.5, 0, 0}));
  EXPECT_LT(glm::distance(out.back(), s.vertices.back()), 0.5);
}

}  // namespace
}  // namespace handrig
