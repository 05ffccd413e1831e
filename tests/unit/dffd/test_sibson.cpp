// Sibson coordinates: their defining properties, and agreement with CGAL's reference function.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "dffd/box3.h"
#include "dffd/delaunay.h"
#include "dffd/sibson.h"
#include "support/cgal_reference.h"
#include "support/point_sets.h"

namespace handrig {
namespace {

using testing::CgalSibson;

double hull_size(const std::vector<glm::dvec3>& points) {
  Box3 box;
  for (const auto& p : points) box.extend(p);
  return box.diagonal();
}

// Properties every coordinate vector must have: u >= 0, sum 1, sum u p = x.
void expect_properties(const std::vector<glm::dvec3>& points, const glm::dvec3& x, const std::vector<NeighborWeight>& u,
                       double tol) {
  double sum = 0;
  glm::dvec3 centroid;
  for (const auto& e : u) {
    EXPECT_GE(e.u, 0.0);
    sum += e.u;
    centroid += e.u * points[e.id];
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_LE(glm::distance(centroid, x), tol * hull_size(points)) << "linear precision";
  for (std::size_t i = 1; i < u.size(); ++i) EXPECT_LT(u[i - 1].id, u[i].id) << "rows sorted by id";
}

struct Case {
  const char* name;
  std::vector<glm::dvec3> points;
  std::vector<glm::dvec3> queries;
  double tol;
};

// Compares ours with CGAL on every query; returns how many were inside (compared).
std::size_t compare_with_cgal(const Case& c) {
  Delaunay dt(c.points, {});
  SibsonQuery ours(dt.tets());
  CgalSibson cgal(c.points);
  std::vector<NeighborWeight> a, b;
  std::size_t compared = 0;
  for (const glm::dvec3& x : c.queries) {
    const SibsonStatus status = ours.compute(x, a);
    const bool inside = cgal.coordinates(x, b);
    if (!inside) {
      EXPECT_EQ(status, SibsonStatus::Outside) << c.name;
      continue;
    }
    ++compared;
    EXPECT_NE(status, SibsonStatus::Outside) << c.name;
    std::map<int, double> ref;
    for (const auto& e : b) ref[e.id] += e.u;
    for (const auto& e : a) ref[e.id] -= e.u;
    double worst = 0;
    for (const auto& [id, d] : ref) worst = std::max(worst, std::abs(d));
    EXPECT_LE(worst, c.tol) << c.name << " at (" << x.x << ", " << x.y << ", " << x.z << ")";
    if (worst > c.tol) return compared;  // one report per set is enough
    expect_properties(c.points, x, a, std::max(c.tol, 1e-9));
  }
  return compared;
}

enum class Layout { Uniform, Clustered, JitteredGrid, TubeRings };

struct AgreementParam {
  Layout layout;
  std::size_t n;
};

std::string layout_name(Layout l) {
  switch (l) {
    case Layout::Uniform: return "Uniform";
    case Layout::Clustered: return "Clustered";
    case Layout::JitteredGrid: return "JitteredGrid";
    case Layout::TubeRings: return "TubeRings";
  }
  return "?";
}

class SibsonAgreesWithCgal : public ::testing::TestWithParam<AgreementParam> {};

// 10k queries in the box of the points; tolerances as the issue sets them: 1e-9 for uniform and
// clustered points, 1e-7 for the near-degenerate jittered grids and tube rings.
TEST_P(SibsonAgreesWithCgal, On10kQueries) {
  const auto [layout, n] = GetParam();
  Case c{"", {}, {}, 1e-9};
  switch (layout) {
    case Layout::Uniform: c.points = testing::uniform_points(n, n); break;
    case Layout::Clustered: c.points = testing::clustered_points(n, n + 1); break;
    case Layout::JitteredGrid: c.points = testing::jittered_grid(n, 1e-4, n), c.tol = 1e-7; break;
    case Layout::TubeRings: c.points = testing::tube_rings(n, n + 3), c.tol = 1e-7; break;
  }
  const std::string name = layout_name(layout);
  c.name = name.c_str();
  c.queries = testing::queries_in_box(c.points, 10000, 0.0, n + 7);
  EXPECT_GT(compare_with_cgal(c), 500u) << "most queries should be inside the hull";
}

std::vector<AgreementParam> agreement_params() {
  std::vector<AgreementParam> out;
  for (Layout l : {Layout::Uniform, Layout::Clustered, Layout::JitteredGrid, Layout::TubeRings})
    for (std::size_t n : {10, 100, 1000, 5000}) out.push_back({l, n});
  return out;
}

INSTANTIATE_TEST_SUITE_P(PointSets, SibsonAgreesWithCgal, ::testing::ValuesIn(agreement_params()),
                         [](const auto& info) { return layout_name(info.param.layout) + std::to_string(info.param.n); });

// As a rig lays its points on a skin: constraint points on a closed surface (here a sphere), a
// shell of standard points 3% outside it, a few inside; the queries are skin vertices, on the
// same surface between the constraint points, so nearly in the planes of the facets that join
// them. There Watson's decomposition cancels most (sibson.cpp); its coordinates must still agree
// with CGAL's, to the near-degenerate sets' tolerance (CGAL's own edge walk is not exact there).
TEST(Sibson, SkinLikeQueriesNearFacetPlanesAgreeWithCgal) {
  std::mt19937_64 rng(41);
  std::normal_distribution<double> g(0.0, 1.0);
  auto on_sphere = [&](double radius) {
    const glm::dvec3 d{g(rng), g(rng), g(rng)};
    return radius * glm::normalize(d);
  };
  Case c{"SkinLike", {}, {}, 1e-7};
  for (int i = 0; i < 600; ++i) c.points.push_back(on_sphere(1.0));
  for (int i = 0; i < 300; ++i) c.points.push_back(on_sphere(1.03));
  for (int i = 0; i < 20; ++i) c.points.push_back(on_sphere(0.5));
  for (int i = 0; i < 10000; ++i) c.queries.push_back(on_sphere(1.0));
  EXPECT_GT(compare_with_cgal(c), 9000u) << "the queries are inside the shell";
}

TEST(Sibson, DeltaPropertyAtThePoints) {
  const auto points = testing::uniform_points(200, 3);
  Delaunay dt(points, {});
  SibsonQuery q(dt.tets());
  std::vector<NeighborWeight> u;
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_EQ(q.compute(points[i], u), SibsonStatus::AtPoint);
    ASSERT_EQ(u.size(), 1u);
    EXPECT_EQ(u[0].id, static_cast<int>(i));
    EXPECT_EQ(u[0].u, 1.0);
  }
}

TEST(Sibson, OutsideAndOnTheHullHaveNoCoordinates) {
  // The unit cube's corners plus interior points: the hull is the cube.
  std::vector<glm::dvec3> points;
  for (int i = 0; i < 8; ++i) points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  for (const auto& p : testing::uniform_points(50, 4)) points.push_back(p * 0.8 + glm::dvec3{0.1, 0.1, 0.1});
  Delaunay dt(points, {});
  SibsonQuery q(dt.tets());
  std::vector<NeighborWeight> u;
  EXPECT_EQ(q.compute({1.5, 0.5, 0.5}, u), SibsonStatus::Outside);
  EXPECT_TRUE(u.empty());
  EXPECT_EQ(q.compute({-1e-9, 0.5, 0.5}, u), SibsonStatus::Outside);
  EXPECT_EQ(q.compute({0.0, 0.5, 0.5}, u), SibsonStatus::Outside) << "exactly on a hull facet";
  EXPECT_EQ(q.compute({0.5, 0.0, 0.0}, u), SibsonStatus::Outside) << "exactly on a hull edge";
  EXPECT_EQ(q.compute({1e-9, 0.5, 0.5}, u), SibsonStatus::Inside);
  expect_properties(points, {1e-9, 0.5, 0.5}, u, 1e-9);
}

TEST(Sibson, OneOffFunctionMatchesTheQueryObject) {
  const auto points = testing::uniform_points(60, 5);
  const glm::dvec3 x{0.4, 0.5, 0.6};
  const auto once = sibson_coordinates(points, x);
  Delaunay dt(points, {});
  SibsonQuery q(dt.tets());
  std::vector<NeighborWeight> u;
  ASSERT_EQ(q.compute(x, u), SibsonStatus::Inside);
  ASSERT_EQ(once.size(), u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    EXPECT_EQ(once[i].id, u[i].id);
    EXPECT_DOUBLE_EQ(once[i].u, u[i].u);
  }
}

}  // namespace
}  // namespace handrig

namespace handrig {
namespace {

// The in-sphere filter trusts center_error(): it must bound the stored centre's true error, for
// well-shaped cells and for slivers (the cells of near-cospherical rings and grids).
TEST(Sibson, CenterErrorBoundsTheRoundedCircumcenter) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int slivers = 0;
  for (int i = 0; i < 3000; ++i) {
    const glm::dvec3 p0{u(rng), u(rng), u(rng)}, p1{u(rng), u(rng), u(rng)}, p2{u(rng), u(rng), u(rng)};
    glm::dvec3 p3{u(rng), u(rng), u(rng)};
    if (i % 2) {  // flatten towards the plane of the first three: slivers down to 1e-12 thick
      const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
      const double t = std::pow(10.0, -1 - (i % 12));
      p3 = p3 - (glm::dot(p3 - p0, n) / glm::dot(n, n)) * n + (t / glm::length(n)) * n;
      ++slivers;
    }
    const Delaunay dt(std::vector<glm::dvec3>{p0, p1, p2, p3}, {});
    const TetMesh& t = dt.tets();
    ASSERT_EQ(t.cell_count(), 1u);
    const auto& v = t.cells[0];
    const glm::dvec3 exact = testing::exact_circumcenter(t.points[v[0]], t.points[v[1]], t.points[v[2]], t.points[v[3]]);
    const glm::dvec3& center = t.spheres[0].center;
    const double actual = glm::distance(center, exact);
    const double bound = center_error(t.points[v[0]], t.points[v[1]], t.points[v[2]], t.points[v[3]], center);
    EXPECT_LE(actual, bound + 1e-16 * glm::length(exact)) << "tetrahedron " << i;
  }
  EXPECT_GT(slivers, 1000);
}

}  // namespace
}  // namespace handrig
