// Float rows summed in float (the default) against the double rows: the error bound stated in
// row_kernel.h holds vertex by vertex, stays under 1e-6 of the mesh's size for a bent finger, the
// rest pose is exact, and translations and affine motions are reproduced to that bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <random>

#include "dffd/bezier.h"
#include "dffd/deformer.h"
#include "support/point_sets.h"

namespace handrig {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Mesh vertices random in [0, 1]^3, control points a jittered lattice over [-0.1, 1.1]^3; with
// `weighted`, two weighted ones (so the one-weighted and general rows are there too).
struct Scene {
  explicit Scene(bool weighted = true) {
    if (!weighted) return;
    controls[100].kind = PointKind::Inflation;
    controls[150].weight = 2.0;
  }
  std::vector<glm::dvec3> vertices = testing::uniform_points(4000, 21);
  std::vector<ControlPoint> controls = [] {
    auto p = testing::jittered_grid(216, 0.2, 22);
    for (auto& x : p) x = x * 1.2 - glm::dvec3{0.1, 0.1, 0.1};
    return testing::as_controls(p);
  }();
  double size() const { return std::sqrt(3.0); }  // the vertices' box diagonal, near enough
};

glm::dmat3 rotation_x(double degrees) {
  const double a = degrees * kPi / 180, c = std::cos(a), s = std::sin(a);
  return glm::dmat3(1, 0, 0, 0, c, s, 0, -s, c);  // columns
}

// A finger bending: points above y = 0.5 turn by 70 degrees about the x axis through (0.5, 0.5, 0.5).
ControlPose bent(const std::vector<ControlPoint>& controls) {
  ControlPose pose;
  const glm::dmat3 R = rotation_x(70);
  const glm::dvec3 c{0.5, 0.5, 0.5};
  for (const auto& p : controls) {
    const bool moves = p.rest.y > 0.5;
    pose.positions.push_back(moves ? c + R * (p.rest - c) : p.rest);
    pose.jacobians.push_back(moves ? R : glm::dmat3(1.0));
  }
  return pose;
}

std::string relative(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

TEST(Precision, FloatRowsStayWithinTheStatedBoundOfTheDoubleRows) {
  Scene s;
  Deformer single(s.vertices, s.controls, {.degree = 3});
  Deformer exact(s.vertices, s.controls, {.degree = 3, .double_coefficients = true});
  const ControlPose pose = bent(s.controls);
  const auto a = single.deform(pose), b = exact.deform(pose);
  // A bound per vertex and component (row_kernel.h) for the plain rows, from the coefficients of
  // the double rows: the coordinates' rounding and the float sums, a few 2^-24 of each term; and
  // x - p_i formed from coordinates rounded relative to the mesh's centre, 2^-24 of their
  // distances to it times alpha_i / 2 |J_i - I|.
  const auto nodes = single.nodes();
  glm::dvec3 lo = s.vertices[0], hi = s.vertices[0];
  for (const auto& x : s.vertices) lo = glm::min(lo, x), hi = glm::max(hi, x);
  const glm::dvec3 centre = 0.5 * (lo + hi);
  std::vector<glm::dvec3> motion(nodes.size(), glm::dvec3{});
  std::vector<glm::dmat3> turn(nodes.size(), glm::dmat3(0.0));
  for (std::size_t k = 0; k < s.controls.size(); ++k) {
    motion[single.node_of_control(k)] = pose.positions[k] - s.controls[k].rest;
    turn[single.node_of_control(k)] = *pose.jacobians[k] - glm::dmat3(1.0);
  }
  const auto far = [&](const glm::dvec3& p) {
    const glm::dvec3 d = glm::abs(p - centre);
    return std::max({d.x, d.y, d.z});
  };
  double worst = 0;
  std::size_t checked = 0;
  std::vector<double> v, alpha;
  std::vector<glm::dvec3> p, beta;
  for (int x = 0; x < static_cast<int>(s.vertices.size()); ++x) {
    worst = std::max(worst, glm::distance(a[x], b[x]));
    const auto row = exact.row(x);
    bool weighted = false;
    for (const auto& e : row) weighted = weighted || e.id == single.node_of_control(100) || e.id == single.node_of_control(150);
    if (weighted || row.size() < 2) continue;  // the bound below is the plain rows'
    v.clear(), p.clear();
    for (const auto& e : row) v.push_back(e.u), p.push_back(nodes[e.id]);
    alpha.resize(v.size()), beta.resize(v.size());
    cubic_coefficients(v, p, alpha, beta);
    for (int k = 0; k < 3; ++k) {
      double sum = 0;
      for (std::size_t e = 0; e < row.size(); ++e) {
        sum += std::abs(alpha[e]) * std::abs(motion[row[e].id][k]);
        const double reach = std::abs(alpha[e]) * (far(s.vertices[x]) + far(p[e]));
        for (int j = 0; j < 3; ++j) sum += std::abs(turn[row[e].id][j][k]) * (std::abs(beta[e][j]) + reach);
      }
      const double bound = (row.size() + 8) * 0x1p-24 * sum;
      EXPECT_LE(std::abs(a[x][k] - b[x][k]), bound + 1e-15) << "vertex " << x << " axis " << k;
    }
    ++checked;
  }
  EXPECT_GT(checked, s.vertices.size() / 2);
  RecordProperty("worst_over_size", relative(worst / s.size()));
  EXPECT_GT(worst, 0.0) << "single precision should differ somewhere";
  EXPECT_LE(worst, 1e-6 * s.size());
}

TEST(Precision, SingleCoefficientsAgreeWithTheBernsteinSum) {
  Scene s;
  Deformer d(s.vertices, s.controls, {.degree = 3});
  ControlPose pose = bent(s.controls);
  pose.weights.assign(s.controls.size(), 1.0);
  pose.weights[100] = 2.5;
  double worst = 0;
  const auto fast = d.deform(pose), reference = d.deform_reference(pose);
  for (std::size_t x = 0; x < fast.size(); ++x) worst = std::max(worst, glm::distance(fast[x], reference[x]));
  RecordProperty("worst_over_size", relative(worst / s.size()));
  EXPECT_LE(worst, 1e-6 * s.size());
}

TEST(Precision, TheRestPoseIsExactInSinglePrecision) {
  Scene s(false);  // weights other than 1 change the rest pose
  for (int degree : {1, 3}) {
    Deformer d(s.vertices, s.controls, {.degree = degree});
    ControlPose rest;
    for (const auto& c : s.controls) rest.positions.push_back(c.rest), rest.jacobians.push_back(glm::dmat3(1.0));
    const auto out = d.deform(rest);
    for (std::size_t x = 0; x < out.size(); ++x) ASSERT_EQ(out[x], s.vertices[x]) << "degree " << degree << " vertex " << x;
  }
}

// Partition of unity: a translation t with J = I moves every vertex by t, to 2^-24 sum |alpha| |t|;
// linear precision: an affine motion is reproduced to the stated bound, here under 1e-6 of the size.
TEST(Precision, TranslationsAndAffineMotionsAreReproducedInSinglePrecision) {
  Scene s(false);  // weights other than 1 break linear precision
  Deformer d(s.vertices, s.controls, {.degree = 3, .cage = {.enabled = false}});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  glm::dmat3 A = rotation_x(35);
  for (int i = 0; i < 9; ++i) A[i % 3][i / 3] += 0.2 * u(rng);
  const glm::dvec3 t{0.4, -0.3, 0.5};
  for (const glm::dmat3& M : {glm::dmat3(1.0), A}) {
    ControlPose pose;
    for (const auto& c : s.controls) pose.positions.push_back(M * c.rest + t), pose.jacobians.push_back(M);
    const auto out = d.deform(pose);
    double worst = 0;
    for (std::size_t x = 0; x < out.size(); ++x)
      if (d.binding(static_cast<int>(x)) != VertexBinding::Outside)
        worst = std::max(worst, glm::distance(out[x], M * s.vertices[x] + t));
    RecordProperty(M == glm::dmat3(1.0) ? "translation_over_size" : "affine_over_size", relative(worst / s.size()));
    EXPECT_LE(worst, 1e-6 * s.size());
    EXPECT_GT(worst, 0.0);
  }
}

TEST(Precision, FloatRowsKeepEightBytesAnEntryAndTwoSumsARow) {
  Scene s;
  Deformer single(s.vertices, s.controls, {.degree = 3});
  Deformer exact(s.vertices, s.controls, {.degree = 3, .double_coefficients = true});
  // The double rows keep each coordinate in double as well (8 bytes an entry more) and no sums;
  // the float rows keep, in a row of two or more entries with at most one weighted neighbour,
  // q and c (16 bytes) and, with one, the weighted neighbour's place (4 bytes).
  const int weighted[2] = {single.node_of_control(100), single.node_of_control(150)};
  std::size_t entries = 0, plain = 0, one_weighted = 0;
  for (std::size_t x = 0; x < s.vertices.size(); ++x) {
    const auto row = single.row(static_cast<int>(x));
    entries += row.size();
    int n = 0;
    for (const auto& e : row) n += e.id == weighted[0] || e.id == weighted[1];
    if (row.size() < 2) continue;
    if (n == 0) plain += 1;
    if (n == 1) one_weighted += 1;
  }
  ASSERT_GT(one_weighted, 0u);
  const double more = static_cast<double>(exact.frozen_bytes()) - static_cast<double>(single.frozen_bytes());
  EXPECT_EQ(more, 8.0 * entries - 16.0 * plain - 20.0 * one_weighted);
}

}  // namespace
}  // namespace handrig
