// The orbit camera: an orthonormal basis in every orientation, matrices that agree with project(),
// named views that look from the documented side and frame every corner of a box.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dffd/box3.h"
#include "view/camera.h"
#include "view/projection.h"

namespace handrig::view {
namespace {

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Camera, BasisIsOrthonormalAndRightHandedInEveryOrientation) {
  for (double yaw : {-180.0, -45.0, 0.0, 30.0, 90.0, 135.0})
    for (double pitch : {-90.0, -60.0, 0.0, 25.0, 89.0, 90.0}) {
      Camera c;
      c.yaw_deg = yaw;
      c.pitch_deg = pitch;
      const glm::dvec3 f = c.forward(), r = c.right(), u = c.up();
      EXPECT_NEAR(glm::length(f), 1, 1e-12);
      EXPECT_NEAR(glm::length(r), 1, 1e-12);
      EXPECT_NEAR(glm::length(u), 1, 1e-12);
      EXPECT_NEAR(glm::dot(f, r), 0, 1e-12);
      EXPECT_NEAR(glm::dot(f, u), 0, 1e-12);
      expect_near(glm::cross(r, u), -f, 1e-12);  // view space +z points back at the eye
      const double y = yaw * M_PI / 180, p = pitch * M_PI / 180;
      expect_near(r, {std::cos(y), 0, -std::sin(y)}, 1e-15);  // whatever the pitch
      expect_near(-f, {std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y)}, 1e-15);
    }
}

TEST(Camera, YawZeroPitchZeroLooksFromPlusZ) {
  Camera c;
  c.target = {1, 2, 3};
  c.distance = 10;
  expect_near(c.eye(), {1, 2, 13}, 1e-12);
  expect_near(c.right(), {1, 0, 0}, 1e-12);
  expect_near(c.up(), {0, 1, 0}, 1e-12);
}

TEST(Camera, ViewMatrixSendsEyeToOriginAndTargetDownMinusZ) {
  Camera c;
  c.target = {1, -2, 0.5};
  c.distance = 7;
  c.yaw_deg = 40;
  c.pitch_deg = -20;
  const glm::dvec4 e = c.view_matrix() * glm::dvec4(c.eye(), 1);
  const glm::dvec4 t = c.view_matrix() * glm::dvec4(c.target, 1);
  EXPECT_NEAR(e[0], 0, 1e-12);
  EXPECT_NEAR(e[1], 0, 1e-12);
  EXPECT_NEAR(e[2], 0, 1e-12);
  EXPECT_NEAR(t[0], 0, 1e-12);
  EXPECT_NEAR(t[1], 0, 1e-12);
  EXPECT_NEAR(t[2], -7, 1e-12);
}

TEST(Camera, MatricesAgreeWithProjectAndMapNearFarToDepthRange) {
  Camera c;
  c.target = {0, 5, 0};
  c.distance = 30;
  c.yaw_deg = -45;
  c.pitch_deg = 25;
  c.near_plane = 2;
  c.far_plane = 100;
  const Viewport vp{640, 360};
  const glm::dmat4 pv = c.projection_matrix(vp.aspect()) * c.view_matrix();
  for (const glm::dvec3 p : {glm::dvec3{0, 5, 0}, glm::dvec3{3, 1, -2}, glm::dvec3{-4, 9, 5}, glm::dvec3{1.5, 0, 8}}) {
    const glm::dvec4 clip = pv * glm::dvec4(p, 1);
    const auto s = project(c, vp, p);
    ASSERT_TRUE(s);
    EXPECT_NEAR((clip[0] / clip[3] + 1) * 0.5 * vp.width, s->pixel.x, 1e-9);
    EXPECT_NEAR((1 - clip[1] / clip[3]) * 0.5 * vp.height, s->pixel.y, 1e-9);
    EXPECT_NEAR(clip[3], s->depth, 1e-9);
  }
  const glm::dvec3 on_near = c.eye() + c.forward() * c.near_plane, on_far = c.eye() + c.forward() * c.far_plane;
  const glm::dvec4 n = pv * glm::dvec4(on_near, 1), f = pv * glm::dvec4(on_far, 1);
  EXPECT_NEAR(n[2] / n[3], -1, 1e-9);
  EXPECT_NEAR(f[2] / f[3], 1, 1e-9);
}

TEST(Camera, OrbitClampsPitchAndWrapsYawDollyScalesPanMovesTarget) {
  Camera c;
  c.orbit(370, 120);
  EXPECT_NEAR(c.yaw_deg, 10, 1e-12);
  EXPECT_EQ(c.pitch_deg, 90);
  c.orbit(0, -200);
  EXPECT_EQ(c.pitch_deg, -90);
  c = Camera{};
  const double d = c.distance, n = c.near_plane;
  c.dolly(0.5);
  EXPECT_DOUBLE_EQ(c.distance, d * 0.5);
  EXPECT_DOUBLE_EQ(c.near_plane, n * 0.5);
  EXPECT_THROW(c.dolly(0), std::invalid_argument);
  c.pan(2, 3);
  expect_near(c.target, {2, 3, 0}, 1e-12);
}

TEST(NamedViews, NamesRoundTrip) {
  EXPECT_EQ(named_view_names().size(), 5u);
  for (const auto& name : named_view_names()) {
    const auto v = parse_named_view(name);
    ASSERT_TRUE(v) << name;
    EXPECT_EQ(to_string(*v), name);
  }
  EXPECT_EQ(parse_named_view("three_quarter"), NamedView::three_quarter);
  EXPECT_FALSE(parse_named_view("top"));
}

/// A hand-sized box: x in [-4, 5] (thumb on -x), fingers up to y = 19, 3 cm thick.
const Box3 kHandBox{{-4, 0, -1.5}, {5, 19, 1.5}};

/// The image position of `p` relative to the image centre, in pixels (x right, y down).
Pixel from_center(const Camera& c, const Viewport& vp, const glm::dvec3& p) {
  const auto s = project(c, vp, p);
  EXPECT_TRUE(s);
  return {s->pixel.x - vp.width / 2.0, s->pixel.y - vp.height / 2.0};
}

TEST(NamedViews, LookFromTheDocumentedSidesWithTheDocumentedOrientation) {
  const Viewport vp{800, 600};
  const glm::dvec3 c = kHandBox.center();
  const glm::dvec3 thumb = c + glm::dvec3{-3, 0, 0}, tips = c + glm::dvec3{0, 5, 0}, back = c + glm::dvec3{0, 0, 1};

  const Camera b = frame_box(kHandBox, NamedView::back, vp.aspect());
  EXPECT_GT(b.eye().z, c.z + 1);
  EXPECT_LT(from_center(b, vp, thumb).x, -1);  // thumb on the left
  EXPECT_LT(from_center(b, vp, tips).y, -1);   // fingers up

  const Camera p = frame_box(kHandBox, NamedView::palm, vp.aspect());
  EXPECT_LT(p.eye().z, c.z - 1);
  EXPECT_GT(from_center(p, vp, thumb).x, 1);
  EXPECT_LT(from_center(p, vp, tips).y, -1);

  const Camera s = frame_box(kHandBox, NamedView::side, vp.aspect());
  EXPECT_LT(s.eye().x, c.x - 1);
  EXPECT_GT(from_center(s, vp, back).x, 0.5);  // back of the hand on the right
  EXPECT_LT(from_center(s, vp, tips).y, -1);

  const Camera f = frame_box(kHandBox, NamedView::front, vp.aspect());
  EXPECT_GT(f.eye().y, kHandBox.hi.y);
  EXPECT_NEAR(f.eye().x, c.x, 1e-9);
  EXPECT_LT(from_center(f, vp, back).y, -0.5);  // back of the hand at the top
  EXPECT_GT(from_center(f, vp, thumb).x, 1);    // thumb on the right

  const Camera q = frame_box(kHandBox, NamedView::three_quarter, vp.aspect());
  EXPECT_LT(q.eye().x, c.x - 1);
  EXPECT_GT(q.eye().z, c.z + 1);
  EXPECT_GT(q.eye().y, c.y + 1);
  EXPECT_NEAR(-(q.eye() - c).x, (q.eye() - c).z, 1e-9);  // halfway between back and side
}

TEST(NamedViews, FrameEveryCornerInsideTheImageTightly) {
  const double margin = 0.08;
  for (const Viewport vp : {Viewport{800, 600}, Viewport{300, 900}, Viewport{512, 512}})
    for (const auto& name : named_view_names()) {
      const Camera cam = frame_box(kHandBox, *parse_named_view(name), vp.aspect(), 30, margin);
      double widest = 0;  // largest |ndc| of a corner, in x or y
      for (int k = 0; k < 8; ++k) {
        const glm::dvec3 corner{(k & 1) ? kHandBox.hi.x : kHandBox.lo.x, (k & 2) ? kHandBox.hi.y : kHandBox.lo.y,
                          (k & 4) ? kHandBox.hi.z : kHandBox.lo.z};
        const auto s = project(cam, vp, corner);
        ASSERT_TRUE(s) << name;
        EXPECT_GE(s->pixel.x, 0) << name;
        EXPECT_LE(s->pixel.x, vp.width) << name;
        EXPECT_GE(s->pixel.y, 0) << name;
        EXPECT_LE(s->pixel.y, vp.height) << name;
        EXPECT_GT(s->depth, cam.near_plane) << name;
        EXPECT_LT(s->depth, cam.far_plane) << name;
        widest = std::max({widest, std::abs(2 * s->pixel.x / vp.width - 1), std::abs(2 * s->pixel.y / vp.height - 1)});
      }
      EXPECT_NEAR(widest, 1 - margin, 1e-9) << name << " " << vp.width << "x" << vp.height;
    }
}

TEST(NamedViews, BoundsOfPointsIsTheirBox) {
  const std::vector<glm::dvec3> points{{1, -2, 3}, {-4, 5, 0}, {2, 0, -1}};
  const Box3 box = bounds_of(points);
  EXPECT_EQ(box.lo, (glm::dvec3{-4, -2, -1}));
  EXPECT_EQ(box.hi, (glm::dvec3{2, 5, 3}));
  EXPECT_TRUE(bounds_of({}).empty());
}

TEST(NamedViews, FrameADegenerateBoxAsACentimetreCube) {
  Box3 point;
  point.extend({2, 3, 4});
  const Camera c = frame_box(point, NamedView::back, 1.0);
  expect_near(c.target, {2, 3, 4}, 1e-12);
  EXPECT_GT(c.distance, 0.5);
  EXPECT_LT(c.distance, 10);
  const Camera e = frame_box(Box3{}, NamedView::side, 1.0);
  expect_near(e.target, {0, 0, 0}, 1e-12);
  EXPECT_THROW(frame_box(kHandBox, NamedView::back, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace handrig::view
