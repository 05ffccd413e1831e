// Degenerate input: a clear InputError, never a crash.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dffd/deformer.h"
#include "dffd/error.h"
#include "support/point_sets.h"

namespace handrig {
namespace {

using ::testing::HasSubstr;

std::string error_of(std::span<const glm::dvec3> vertices, const std::vector<ControlPoint>& controls, DffdOptions o = {}) {
  try {
    Deformer d(vertices, controls, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const std::vector<glm::dvec3> kVertices = testing::uniform_points(50, 1);
const std::vector<ControlPoint> kGood = testing::as_controls(testing::jittered_grid(27, 0.1, 2));

TEST(Degenerate, FewerThanFourControlPoints) {
  const std::vector<ControlPoint> three(kGood.begin(), kGood.begin() + 3);
  EXPECT_THAT(error_of(kVertices, three), HasSubstr("at least 4 control points, got 3"));
  EXPECT_THAT(error_of(kVertices, {}), HasSubstr("got 0"));
}

TEST(Degenerate, AllCoplanar) {
  std::vector<ControlPoint> flat;
  for (int i = 0; i < 20; ++i) flat.push_back({{i * 0.1, (i % 4) * 0.3, 0.5}, PointKind::Standard, 1.0, {}});
  EXPECT_THAT(error_of(kVertices, flat), HasSubstr("lie in one plane"));
  EXPECT_THAT(error_of(kVertices, flat, {.cage = {.enabled = false}}), HasSubstr("lie in one plane"));
}

TEST(Degenerate, TwoPointsAtOnePlaceAreBothNamed) {
  auto twice = kGood;
  twice[17].rest = twice[4].rest;
  EXPECT_THAT(error_of(kVertices, twice), HasSubstr("control point 4 and control point 17 are at the same place"));
}

TEST(Degenerate, NonFiniteNumbers) {
  auto bad = kGood;
  bad[2].rest.y = NAN;
  EXPECT_THAT(error_of(kVertices, bad), HasSubstr("control point 2: position is not finite"));
  bad = kGood;
  bad[3].weight = INFINITY;
  EXPECT_THAT(error_of(kVertices, bad), HasSubstr("control point 3: weight"));
  bad = kGood;
  bad[3].weight = 0;
  EXPECT_THAT(error_of(kVertices, bad), HasSubstr("control point 3: weight"));
  auto vertices = kVertices;
  vertices[9].z = INFINITY;
  EXPECT_THAT(error_of(vertices, kGood), HasSubstr("mesh vertex 9 is not finite"));
}

TEST(Degenerate, EmptyMesh) { EXPECT_THAT(error_of({}, kGood), HasSubstr("the mesh has no vertices")); }

TEST(Degenerate, BadDegreeAndCage) {
  EXPECT_THAT(error_of(kVertices, kGood, {.degree = 2}), HasSubstr("degree must be 1 or 3, got 2"));
  EXPECT_THAT(error_of(kVertices, kGood, {.cage = {.enabled = true, .scale = 0.5}}), HasSubstr("cage scale"));
}

TEST(Degenerate, ConstraintVertices) {
  auto bad = kGood;
  bad.push_back({kVertices[3], PointKind::Constraint, 1.0, 3});
  bad.push_back({kVertices[3] + glm::dvec3{1e-3, 0, 0}, PointKind::Constraint, 1.0, 3});
  EXPECT_THAT(error_of(kVertices, bad), HasSubstr("are both bound to vertex 3"));
  // Several clashes: the first point (in order) whose vertex an earlier one took, with that one.
  bad = kGood;
  bad.push_back({kVertices[5], PointKind::Constraint, 1.0, 5});   // 27
  bad.push_back({kVertices[3], PointKind::Constraint, 1.0, 3});   // 28
  bad.push_back({kVertices[5] + glm::dvec3{1e-3, 0, 0}, PointKind::Constraint, 1.0, 5});  // 29
  bad.push_back({kVertices[3] + glm::dvec3{1e-3, 0, 0}, PointKind::Constraint, 1.0, 3});  // 30
  bad.push_back({kVertices[3] + glm::dvec3{0, 1e-3, 0}, PointKind::Constraint, 1.0, 3});  // 31
  EXPECT_THAT(error_of(kVertices, bad), HasSubstr("control points 27 and 29 are both bound to vertex 5"));
  bad = kGood;
  bad.push_back({kVertices[3], PointKind::Constraint, 1.0, 50});
  EXPECT_THAT(error_of(kVertices, bad), HasSubstr("vertex 50 is out of range"));
}

TEST(Degenerate, BadPoses) {
  Deformer d(kVertices, kGood);
  ControlPose pose;
  EXPECT_THROW(d.deform(pose), InputError);
  for (const auto& c : kGood) pose.positions.push_back(c.rest);
  pose.positions[5].x = NAN;
  EXPECT_THROW(d.deform(pose), InputError);
  pose.positions[5].x = 0;
  pose.weights.assign(kGood.size(), -1.0);
  EXPECT_THROW(d.deform(pose), InputError);
}

}  // namespace
}  // namespace handrig
