// Ray picking on triangle meshes: hits agree with an analytic sphere and with a brute-force scan
// of every triangle, follow new positions, pick the triangle under its projected centroid in
// several views, and a ray on the background picks nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>

#include "dffd/box3.h"
#include "mesh/primitives.h"
#include "view/camera.h"
#include "view/projection.h"
#include "view/surface_picker.h"

namespace handrig::view {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Nearest hit by testing every triangle (Moller-Trumbore), the reference.
std::optional<std::pair<int, double>> brute_force(const Mesh& mesh, const Ray& ray) {
  std::optional<std::pair<int, double>> best;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const glm::dvec3 a = mesh.positions[t[0]], e1 = mesh.positions[t[1]] - a, e2 = mesh.positions[t[2]] - a;
    const glm::dvec3 p = glm::cross(ray.direction, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-14) continue;
    const glm::dvec3 s = ray.origin - a, q = glm::cross(s, e1);
    const double u = glm::dot(s, p) / det, v = glm::dot(ray.direction, q) / det, d = glm::dot(e2, q) / det;
    if (u < 0 || v < 0 || u + v > 1 || d <= 0) continue;
    if (!best || d < best->second) best = {{static_cast<int>(f), d}};
  }
  return best;
}

/// Distance along a ray (unit direction) to the sphere of radius r at the origin, from outside.
std::optional<double> analytic_sphere(const Ray& ray, double r) {
  const double b = glm::dot(ray.origin, ray.direction), c = glm::dot(ray.origin, ray.origin) - r * r;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  return t > 0 ? std::optional(t) : std::nullopt;
}

glm::dvec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  const glm::dvec3 v{g(rng), g(rng), g(rng)};
  return glm::normalize(v);
}

void expect_consistent(const Mesh& mesh, const Ray& ray, const SurfaceHit& hit) {
  const auto& t = mesh.triangles[hit.triangle];
  double sum = 0;
  glm::dvec3 p;
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(hit.barycentric[k], 0);
    sum += hit.barycentric[k];
    p += mesh.positions[t[k]] * hit.barycentric[k];
  }
  EXPECT_NEAR(sum, 1, 1e-12);
  EXPECT_NEAR(glm::distance(p, hit.point), 0, 1e-9);
  EXPECT_NEAR(glm::distance(ray.at(hit.distance), hit.point), 0, 1e-9);
}

TEST(SurfacePicker, HitsOnASphereAgreeWithTheAnalyticSphereAndWithBruteForce) {
  const double r = 2;
  const int rings = 32, segments = 64;
  const Mesh sphere = make_uv_sphere(r, rings, segments);
  const SurfacePicker picker(sphere);
  EXPECT_EQ(picker.triangle_count(), sphere.triangles.size());
  // The inscribed polyhedron lies between the sphere and r cos(max half-angle of a facet).
  const double sagitta = r * (1 - std::cos(2 * kPi / segments));
  std::mt19937 rng(7);
  int hits = 0;
  for (int i = 0; i < 400; ++i) {
    const glm::dvec3 origin = random_unit(rng) * 10.0;
    const glm::dvec3 aim = random_unit(rng) * 2.5;  // some rays miss
    Ray ray{origin, glm::normalize(aim - origin)};
    const auto hit = picker.first_hit(ray);
    const auto ref = brute_force(sphere, ray);
    const auto exact = analytic_sphere(ray, r);
    ASSERT_EQ(hit.has_value(), ref.has_value()) << "ray " << i;
    if (!hit) {
      EXPECT_FALSE(analytic_sphere(ray, r - sagitta)) << "missed the inscribed sphere, ray " << i;
      continue;
    }
    ++hits;
    EXPECT_NEAR(hit->distance, ref->second, 1e-9) << "ray " << i;
    ASSERT_TRUE(exact) << "hit the polyhedron but not the circumscribed sphere, ray " << i;
    EXPECT_GE(hit->distance, *exact - 1e-9);
    EXPECT_NEAR(glm::length(hit->point), r, sagitta + 1e-9);
    expect_consistent(sphere, ray, *hit);
  }
  EXPECT_GT(hits, 100);
}

TEST(SurfacePicker, RaysFromInsideHitTheFarWallAndRaysAwayMiss) {
  const Mesh sphere = make_uv_sphere(3, 16, 32);
  const SurfacePicker picker(sphere);
  const auto inside = picker.first_hit({{0, 0, 0}, {0, 0, 1}});
  ASSERT_TRUE(inside);
  EXPECT_NEAR(inside->distance, 3, 0.1);
  EXPECT_FALSE(picker.first_hit({{0, 0, 10}, {0, 0, 1}}));
  EXPECT_FALSE(picker.first_hit({{0, 5, 10}, {0, 0, -1}}));
}

TEST(SurfacePicker, FollowsUpdatedPositions) {
  Mesh sphere = make_uv_sphere(1, 12, 24);
  SurfacePicker picker(sphere);
  const Ray ray{{5, 0.05, 0.05}, {-1, 0, 0}};
  const auto before = picker.first_hit(ray);
  ASSERT_TRUE(before);
  for (auto& p : sphere.positions) p = p * 2.0 + glm::dvec3{-1, 0, 0};  // now spans x in [-3, 1]
  picker.update_positions(sphere.positions);
  const Ray scaled{{5, 0.1, 0.1}, {-1, 0, 0}};  // the same line, through the scaled sphere
  const auto after = picker.first_hit(scaled);
  ASSERT_TRUE(after);
  EXPECT_EQ(after->triangle, before->triangle);
  EXPECT_NEAR(glm::distance(after->point, before->point * 2.0 + glm::dvec3{-1, 0, 0}), 0, 1e-9);
  expect_consistent(sphere, scaled, *after);
  EXPECT_THROW(picker.update_positions(std::vector<glm::dvec3>(3)), std::invalid_argument);
}

TEST(SurfacePicker, FreeFunctionAgreesWithThePicker) {
  const Mesh capsule = make_capsule(0.8, 5, 6, 10, 24);
  const Ray ray{{0.1, 2.5, 10}, {0, 0, -1}};
  const auto a = SurfacePicker(capsule).first_hit(ray);
  const auto b = pick_surface(ray, capsule.positions, capsule.triangles);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->triangle, b->triangle);
  EXPECT_EQ(a->distance, b->distance);
  EXPECT_NEAR(std::hypot(a->point.x, a->point.z), 0.8, 0.8 * (1 - std::cos(kPi / 24)) + 1e-9);  // a facet of the 24-gon
  EXPECT_GT(a->point.z, 0);
}

TEST(SurfacePicker, DegenerateTrianglesAreNeverHitAndBadIndicesThrow) {
  const std::vector<glm::dvec3> positions{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  const std::vector<std::array<int, 3>> flat{{0, 1, 3}};  // collinear
  EXPECT_FALSE(pick_surface({{0.5, 0, 1}, {0, 0, -1}}, positions, flat));
  const std::vector<std::array<int, 3>> bad{{0, 1, 4}};
  EXPECT_THROW(SurfacePicker(positions, bad), std::invalid_argument);
  const std::vector<std::array<int, 3>> one{{0, 1, 2}};
  const auto hit = pick_surface({{0.25, 0.25, 1}, {0, 0, -1}}, positions, one);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->barycentric[0], 0.5, 1e-12);
  EXPECT_NEAR(hit->barycentric[1], 0.25, 1e-12);
  EXPECT_NEAR(hit->barycentric[2], 0.25, 1e-12);
  EXPECT_NEAR(hit->distance, 1, 1e-12);
}

/// A ray aimed at the centre of a closed convex mesh always hits it, also when it passes exactly
/// through a vertex or along the shared edge of two triangles (the tree's predicates are exact).
TEST(SurfacePicker, RaysThroughVerticesAndEdgesOfAClosedMeshHit) {
  const Mesh sphere = make_uv_sphere(1.0, 24, 48);
  const SurfacePicker picker(sphere);
  std::vector<glm::dvec3> targets(sphere.positions);
  for (const auto& t : sphere.triangles)
    for (int k = 0; k < 3; ++k) targets.push_back((sphere.positions[t[k]] + sphere.positions[t[(k + 1) % 3]]) * 0.5);
  int missed = 0;
  for (const glm::dvec3& target : targets) {
    for (const double far : {3.0, 7.3}) {
      const Ray ray{target * far, -glm::normalize(target)};
      const auto hit = picker.first_hit(ray);
      if (!hit) {
        ++missed;
        continue;
      }
      EXPECT_NEAR(glm::distance(hit->point, target), 0, 1e-9) << "ray from " << far << " x the point (" << target.x << ", " << target.y << ", " << target.z << ")";
      expect_consistent(sphere, ray, *hit);
    }
  }
  EXPECT_EQ(missed, 0) << "of " << 2 * targets.size() << " rays";
}

/// The pixel at the projected centroid of a triangle facing the camera picks that triangle, in
/// every named view, on the rest capsule and on a bent copy of it.
TEST(SurfacePicker, TheProjectedCentroidOfAFacingTrianglePicksIt) {
  Mesh finger = make_capsule(0.9, 6, 6, 12, 32);
  Mesh bent = finger;
  for (auto& p : bent.positions) {  // bend about the x axis above y = 3, 40 degrees
    if (p.y <= 3) continue;
    const double a = 40 * kPi / 180 * std::min(1.0, (p.y - 3) / 3), c = std::cos(a), s = std::sin(a);
    const double y = p.y - 3, z = p.z;
    p.y = 3 + c * y - s * z;
    p.z = s * y + c * z;
  }
  const Viewport vp{640, 480};
  for (const Mesh* mesh : {&finger, &bent}) {
    Box3 box;
    for (const auto& p : mesh->positions) box.extend(p);
    SurfacePicker picker(*mesh);
    for (const auto& name : named_view_names()) {
      const Camera cam = frame_box(box, *parse_named_view(name), vp.aspect());
      int checked = 0;
      for (std::size_t f = 0; f < mesh->triangles.size(); f += 37) {
        const auto& t = mesh->triangles[f];
        const glm::dvec3 a = mesh->positions[t[0]], b = mesh->positions[t[1]], c = mesh->positions[t[2]];
        const glm::dvec3 centroid = (a + b + c) * (1.0 / 3), n = glm::cross(b - a, c - a);
        if (glm::dot(glm::normalize(n), glm::normalize(cam.eye() - centroid)) < 0.3) continue;  // not facing
        const auto s = project(cam, vp, centroid);
        ASSERT_TRUE(s);
        const auto hit = picker.first_hit(pixel_ray(cam, vp, s->pixel));
        ASSERT_TRUE(hit) << name << " triangle " << f;
        if (glm::distance(hit->point, centroid) > 1e-6) continue;  // hidden behind another part (bent finger)
        EXPECT_EQ(hit->triangle, static_cast<int>(f)) << name;
        EXPECT_NEAR(hit->barycentric[0], 1.0 / 3, 1e-6);
        ++checked;
      }
      EXPECT_GT(checked, 5) << name;
      EXPECT_FALSE(picker.first_hit(pixel_ray(cam, vp, pixel_center(2, 2)))) << name << ": background";
    }
  }
}

}  // namespace
}  // namespace handrig::view
