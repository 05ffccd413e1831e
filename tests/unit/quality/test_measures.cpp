// The measures on constructed cases whose answer is known by hand: boxes (volume, faces turned over
// by a mirror, vertices inside), split vertices (seams), and rigid motions (rigidity).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quality/non_finite.h"
#include "quality/region_volume.h"
#include "quality/rigidity.h"
#include "quality/seams.h"
#include "quality/skin_contacts.h"
#include "quality/turned_over_faces.h"

namespace handrig::quality {
namespace {

/// An axis-aligned box from `lo` to `hi`: 8 vertices, 12 triangles counter-clockwise seen from outside.
Mesh box(const glm::dvec3& lo, const glm::dvec3& hi, int first = 0) {
  Mesh m;
  for (int k = 0; k < 8; ++k) m.positions.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m.triangles.push_back({first + f[0], first + f[1], first + f[2]});
    m.triangles.push_back({first + f[0], first + f[2], first + f[3]});
  }
  return m;
}

BoneLayout owned_by(std::size_t vertices, int joint) {
  BoneLayout b;
  b.owner.assign(vertices, joint);
  b.segments = {{0, {0, 0, 0}, {0, 1, 0}}};
  return b;
}

TEST(RegionVolume, AClosedBoxEnclosesItsVolume) {
  const Mesh m = box({-1, 0, 2}, {1, 3, 6});  // 2 x 3 x 4
  EXPECT_NEAR(region_volume(m, m.positions, owned_by(8, 0), {0}), 24.0, 1e-12);
  EXPECT_NEAR(region_volume(m, m.positions, owned_by(8, 0), {1}), 0.0, 1e-12);  // another bone's region is empty
}

TEST(RegionVolume, ABoxCutOpenIsClosedAgainByAFanOverItsHole) {
  Mesh m = box({0, 0, 0}, {2, 3, 4});
  m.triangles.erase(m.triangles.begin() + 2, m.triangles.begin() + 4);  // the top (z = 4) face: a square hole
  EXPECT_NEAR(region_volume(m, m.positions, owned_by(8, 0), {0}), 24.0, 1e-12);
}

TEST(TurnedOverFaces, AMirrorTurnsOverTheFacesItDoesNotLeaveParallel) {
  // x -> -x reverses every face's winding; the faces square to x (normals along x) end up with
  // their normal along the rest one again, the 8 faces with normals along y and z turn over.
  const Mesh m = box({-1, -1, -1}, {1, 2, 3});
  std::vector<glm::dvec3> mirrored = m.positions;
  for (glm::dvec3& p : mirrored) p.x = -p.x;
  const Flips none_near = turned_over_faces(m, mirrored, owned_by(8, -1), {}, {});
  EXPECT_EQ(none_near.count, 8);
  EXPECT_EQ(none_near.away_from_creases, 8);
  const Flips all_near = turned_over_faces(m, mirrored, owned_by(8, -1), {}, {{{0, 0, 0}, 10.0}});
  EXPECT_EQ(all_near.count, 8);
  EXPECT_EQ(all_near.away_from_creases, 0);
  // A ball of radius 1.2 about (0, 2.5, 1) holds the centroids of the two faces at y = 2 only, at
  // (-1/3, 2, 5/3) and (1/3, 2, 1/3), both sqrt(1/9 + 1/4 + 4/9) = 0.90 away; the other six stay away.
  EXPECT_EQ(turned_over_faces(m, mirrored, owned_by(8, -1), {}, {{{0, 2.5, 1}, 1.2}}).away_from_creases, 6);
  // A rotation by 180 degrees about z turns every face's normal, and the bone that moves them turns
  // with it: nothing counts as turned over.
  const std::vector<Rigid> world = {rotation_about({0, 0, 0}, axis_rotation({0, 0, 1}, 180))};
  std::vector<glm::dvec3> turned;
  for (const glm::dvec3& p : m.positions) turned.push_back(world[0](p));
  EXPECT_EQ(turned_over_faces(m, turned, owned_by(8, 0), world, {}).count, 0);
  EXPECT_EQ(turned_over_faces(m, turned, owned_by(8, -1), world, {}).count, 8);  // judged as if it stayed
}

TEST(NonFinite, CountsNanAndInfinity) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(non_finite_vertices(std::vector<glm::dvec3>{{0, 0, 0}, {nan, 0, 0}, {0, -inf, 0}, {1, 2, 3}}), 2);
}

TEST(SkinContacts, ABoxInsideAnotherHasItsEightVerticesInsideAndNoCrossingFaces) {
  Mesh both = box({0, 0, 0}, {4, 4, 4});
  const Mesh inner = box({1, 1, 1}, {2, 2, 2}, 8);
  both.positions.insert(both.positions.end(), inner.positions.begin(), inner.positions.end());
  both.triangles.insert(both.triangles.end(), inner.triangles.begin(), inner.triangles.end());
  const SkinContacts nested = skin_contacts(both, both.positions);
  EXPECT_EQ(nested.inside_vertices, 8);
  EXPECT_EQ(nested.intersecting_pairs, 0);
  // Moved half out through the face x = 4, the small box's faces cross the big one's.
  std::vector<glm::dvec3> moved = both.positions;
  for (int v = 8; v < 16; ++v) moved[v].x += 2.5;
  const SkinContacts crossing = skin_contacts(both, moved);
  EXPECT_EQ(crossing.inside_vertices, 4);  // the four at x = 3.5
  EXPECT_GT(crossing.intersecting_pairs, 0);
}

TEST(Seams, CountsTheCopiesPulledApartAndHowFar) {
  const std::vector<glm::dvec3> rest = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 0}};
  const VertexWeld weld = weld_equal_positions(rest);
  std::vector<glm::dvec3> posed = rest;
  EXPECT_EQ(opened_seams(weld, posed).copies, 0);
  posed[4] += glm::dvec3(0, 0.25, 0);
  posed[3] += glm::dvec3(0, 0, -0.5);
  const OpenedSeams opened = opened_seams(weld, posed);
  EXPECT_EQ(opened.copies, 2);
  EXPECT_DOUBLE_EQ(opened.widest, 0.5);
}

/// A chain a -> b -> c -> d along +y.
Skeleton chain() {
  const std::vector<Dof> flex = {Dof{"flex", {-1, 0, 0}, -90, 120}};
  return Skeleton({Joint{"a", -1, {0, 0, 0}, flex}, Joint{"b", 0, {0, 2, 0}, flex}, Joint{"c", 1, {0, 4, 0}, flex},
                   Joint{"d", 2, {0, 6, 0}, flex}});
}

TEST(Rigidity, TheSegmentsBeyondTheNextJointFromABentOneAreCarried) {
  const Skeleton s = chain();
  JointAngles angles = s.rest_angles();
  EXPECT_TRUE(carried_segments(s, angles).empty());
  angles[1][0] = 90;  // bend b: c's and d's bones ride on it
  EXPECT_EQ(carried_segments(s, angles), (std::vector<int>{2, 3}));
  angles[2][0] = 30;  // and c: only d's
  EXPECT_EQ(carried_segments(s, angles), (std::vector<int>{3}));
  angles = s.rest_angles();
  angles[3][0] = 45;  // the last joint carries nothing
  EXPECT_TRUE(carried_segments(s, angles).empty());
}

TEST(Rigidity, ARigidMotionIsNoErrorAndAVertexPushedOffIsMeasuredFromItsSegmentsHalfOn) {
  const Skeleton s = chain();
  // Vertices around the bones, at fractions 0.1, 0.4, 0.6, 0.9 along each.
  std::vector<glm::dvec3> rest;
  for (int j = 0; j < 4; ++j)
    for (const double t : {0.1, 0.4, 0.6, 0.9}) rest.push_back({0.5, 2 * (j + t), 0.3});
  const BoneLayout bones = bone_layout(rest, s);
  JointAngles angles = s.rest_angles();
  angles[1][0] = 90;
  const std::vector<Rigid> world = forward_kinematics(s, angles);
  std::vector<glm::dvec3> posed;
  for (std::size_t v = 0; v < rest.size(); ++v) posed.push_back(world[bones.owner[v]](rest[v]));
  const RigidityError rigid = rigidity_error(rest, posed, bones, carried_segments(s, angles), world);
  EXPECT_EQ(rigid.measured, 4);  // the outer halves of c's and d's bones
  EXPECT_EQ(rigid.distance, 0.0);
  posed[9] += glm::dvec3(0, 0, 0.3);   // c's bone at 0.4: near its joint, not measured
  posed[14] += glm::dvec3(0.2, 0, 0);  // d's bone at 0.6
  const RigidityError off = rigidity_error(rest, posed, bones, carried_segments(s, angles), world);
  EXPECT_NEAR(off.distance, 0.2, 1e-12);
  EXPECT_EQ(off.vertex, 14);
  EXPECT_EQ(off.joint, 3);
}

}  // namespace
}  // namespace handrig::quality
