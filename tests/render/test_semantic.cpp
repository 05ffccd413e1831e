// Checks that do not trust the goldens: spheres land where their centres project, in their kind's
// colour; the heat map is hottest at its peak and neutral far from it; the background gradient
// has its palette colours at the edges; x-ray reveals a sphere hidden inside the skin; bending one
// finger changes only its own pixels; in a parallel projection a sphere is a sharp disc of its radius.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "mesh/primitives.h"
#include "render/offscreen.h"
#include "render/palette.h"
#include "render_support.h"
#include "test_scenes.h"
#include "view/projection.h"

namespace handrig::render::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

class Semantic : public RenderSuite<Semantic> {
 protected:
  Semantic() { vp = {400, 300}; }
};

/// Pixels that differ from `base` by more than `threshold` (colour distance).
Blob changed(const Image& image, const Image& base, double threshold = 0.06) {
  Blob b;
  double sx = 0, sy = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (color_distance(color_at(image, x, y), color_at(base, x, y)) > threshold) {
        sx += x + 0.5, sy += y + 0.5;
        ++b.count;
      }
  if (b.count) b.centroid = {sx / b.count, sy / b.count};
  return b;
}

/// The palette colour of `kind` is nearer (in chromaticity) to `c` than any other kind's.
bool reads_as(const Rgb& c, SphereKind kind) {
  const double mine = chroma_distance(c, palette::of(kind));
  for (SphereKind other : {SphereKind::standard, SphereKind::constraint, SphereKind::inflation})
    if (other != kind && chroma_distance(c, palette::of(other)) <= mine) return false;
  return true;
}

TEST_F(Semantic, ASphereIsCentredWhereItsCentreProjectsAndWearsItsKindsColour) {
  Scene empty;
  empty.display.grid = false;
  view::Camera cam;
  cam.target = {0, 0, 0};
  cam.distance = 30;
  cam.yaw_deg = -30;
  cam.pitch_deg = 15;
  const Image base = render(empty, cam, "semantic_empty");
  const glm::dvec3 centres[] = {{0, 0, 0}, {2.5, 1.5, -1}, {-3, -2, 2}};
  const SphereKind kinds[] = {SphereKind::standard, SphereKind::constraint, SphereKind::inflation};
  for (int i = 0; i < 3; ++i) {
    Scene scene = empty;
    scene.spheres.push_back({centres[i], 0.6, kinds[i]});
    const Image image = render(scene, cam, "semantic_sphere_" + std::to_string(i));
    const Blob blob = changed(image, base);
    const auto s = view::project(cam, vp, centres[i]);
    ASSERT_TRUE(s);
    EXPECT_NEAR(blob.centroid.x, s->pixel.x, 1.0) << "sphere " << i;
    EXPECT_NEAR(blob.centroid.y, s->pixel.y, 1.0) << "sphere " << i;
    const double radius_px = 0.6 / s->depth / std::tan(cam.fov_y_deg * kPi / 360) * vp.height / 2;
    EXPECT_NEAR(blob.count, kPi * radius_px * radius_px, 0.12 * kPi * radius_px * radius_px) << "sphere " << i;
    const int cx = static_cast<int>(s->pixel.x), cy = static_cast<int>(s->pixel.y);
    EXPECT_TRUE(reads_as(color_at(image, cx, cy), kinds[i])) << "sphere " << i << " at its centre pixel";
  }
}

// In a parallel projection every pixel's ray runs along the view direction: a sphere is a disc of
// its radius in the image's scale wherever it is, with a sharp (one-pixel) anti-aliased edge.
TEST_F(Semantic, InAParallelProjectionASphereIsASharpDiscOfItsRadius) {
  Scene empty;
  empty.display.grid = false;
  view::Camera cam;
  cam.distance = 30;
  cam.yaw_deg = -30;
  cam.pitch_deg = 15;
  cam.orthographic = true;
  const Image base = render(empty, cam, "semantic_ortho_empty");
  const double half_height = cam.distance * std::tan(cam.fov_y_deg * kPi / 360);
  const double radius = 0.6, radius_px = radius / half_height * vp.height / 2;
  const glm::dvec3 centres[] = {{0, 0, 0}, {3.5, 2.0, -1}, {-4.5, -2.5, 6}};
  for (int i = 0; i < 3; ++i) {
    Scene scene = empty;
    scene.spheres.push_back({centres[i], radius, SphereKind::standard});
    const Image image = render(scene, cam, "semantic_ortho_sphere_" + std::to_string(i));
    const Blob blob = changed(image, base, 0.02);
    const auto s = view::project(cam, vp, centres[i]);
    ASSERT_TRUE(s);
    EXPECT_NEAR(blob.centroid.x, s->pixel.x, 0.5) << "sphere " << i;
    EXPECT_NEAR(blob.centroid.y, s->pixel.y, 0.5) << "sphere " << i;
    // Every pixel of the disc, and at most a one-pixel anti-aliased fringe around it.
    EXPECT_GE(blob.count, kPi * radius_px * radius_px) << "sphere " << i;
    EXPECT_LE(blob.count, kPi * (radius_px + 1) * (radius_px + 1)) << "sphere " << i;
    double farthest = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        if (color_distance(color_at(image, x, y), color_at(base, x, y)) > 0.02)
          farthest = std::max(farthest, std::hypot(x + 0.5 - s->pixel.x, y + 0.5 - s->pixel.y));
    EXPECT_LT(farthest, radius_px + 2.0) << "sphere " << i << ": its edge is blurred";
    EXPECT_TRUE(reads_as(color_at(image, static_cast<int>(s->pixel.x), static_cast<int>(s->pixel.y)), SphereKind::standard));
  }
}

TEST_F(Semantic, ASelectedSphereGetsAGoldRim) {
  Scene scene;
  scene.display.grid = false;
  scene.spheres.push_back({{-1.5, 0, 0}, 1.0, SphereKind::standard, false});
  scene.spheres.push_back({{1.5, 0, 0}, 1.0, SphereKind::standard, true});
  view::Camera cam;
  cam.distance = 20;
  const Image image = render(scene, cam, "semantic_selection");
  // Just inside each sphere's silhouette, on the side away from the other.
  auto rim_pixel = [&](const glm::dvec3& c, double side) {
    const auto s = view::project(cam, vp, c + glm::dvec3{side * 0.93, 0, 0});
    return color_at(image, static_cast<int>(s->pixel.x), static_cast<int>(s->pixel.y));
  };
  const Rgb plain = rim_pixel({-1.5, 0, 0}, -1), selected = rim_pixel({1.5, 0, 0}, 1);
  EXPECT_LT(color_distance(selected, palette::selected), color_distance(plain, palette::selected) - 0.2);
}

TEST_F(Semantic, TheHeatMapIsHottestAtItsPeakAndNeutralFarFromIt) {
  const double bend = 20;
  const Mesh finger = bent_finger(bend);
  Scene scene;
  scene.skin = skin_of(finger);
  const glm::dvec3 peak_guess = bent_axis_point(4.0, bend) + glm::dvec3{0, 0, 0.9};
  scene.skin.heat = heat_around(finger, peak_guess, 2.5);
  scene.display.heat = true;
  scene.display.grid = false;
  const auto peak_vertex = std::max_element(scene.skin.heat.begin(), scene.skin.heat.end()) - scene.skin.heat.begin();
  const view::Camera cam = view::frame_box(view::bounds_of(finger.positions), view::NamedView::back, vp.aspect());
  const Image image = render(scene, cam, "semantic_heat");

  // The hottest 0.5% of pixels (by the ramp's hue) sit around the peak vertex.
  std::vector<std::pair<double, view::Pixel>> hot;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (const double h = ramp_hue(color_at(image, x, y)); !std::isnan(h)) hot.push_back({h, {x + 0.5, y + 0.5}});
  ASSERT_GT(hot.size(), 500u);
  std::sort(hot.begin(), hot.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const std::size_t top = std::max<std::size_t>(10, static_cast<std::size_t>(image.width) * image.height / 200);
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < top; ++i) sx += hot[i].second.x, sy += hot[i].second.y;
  const auto peak = view::project(cam, vp, finger.positions[peak_vertex]);
  ASSERT_TRUE(peak);
  EXPECT_NEAR(sx / top, peak->pixel.x, 6);
  EXPECT_NEAR(sy / top, peak->pixel.y, 6);

  // Far from the peak (the finger's base, heat 0) the skin is the neutral grey-blue, not the ramp.
  const auto cold = view::project(cam, vp, glm::dvec3{0, -0.2, 0.9});
  ASSERT_TRUE(cold);
  EXPECT_TRUE(std::isnan(ramp_hue(color_at(image, int(cold->pixel.x), int(cold->pixel.y)))));
}

TEST_F(Semantic, TheBackgroundGradientRunsFromTopToBottomColour) {
  Scene scene;
  scene.display.grid = false;
  const Image image = render(scene, view::Camera{}, "semantic_background");
  for (int x : {0, vp.width - 1}) {
    EXPECT_LT(color_distance(color_at(image, x, 0), palette::background_top), 2.5 / 255);
    EXPECT_LT(color_distance(color_at(image, x, vp.height - 1), palette::background_bottom), 2.5 / 255);
  }
  const Rgb middle = color_at(image, vp.width / 2, vp.height / 2);
  EXPECT_NEAR(middle.g, (palette::background_top.g + palette::background_bottom.g) / 2, 2.5 / 255);
  scene.display.background_gradient = false;
  const Image flat = render(scene, view::Camera{}, "semantic_background_flat");
  EXPECT_LT(color_distance(color_at(flat, 0, 0), palette::background_bottom), 1.5 / 255);
}

TEST_F(Semantic, XrayShowsASphereHiddenInsideTheSkin) {
  Scene scene;
  scene.skin = skin_of(make_uv_sphere(3, 32, 64));
  scene.spheres.push_back({{0, 0, 0}, 1.2, SphereKind::standard});
  scene.display.grid = false;
  view::Camera cam;
  cam.distance = 25;
  const auto c = view::project(cam, vp, {0, 0, 0});
  const Image opaque = render(scene, cam, "semantic_xray_off");
  scene.display.xray = true;
  const Image xray = render(scene, cam, "semantic_xray_on");
  const Rgb hidden = color_at(opaque, int(c->pixel.x), int(c->pixel.y));
  const Rgb seen = color_at(xray, int(c->pixel.x), int(c->pixel.y));
  EXPECT_LT(chroma_distance(hidden, palette::skin), chroma_distance(hidden, palette::standard_point));
  EXPECT_LT(chroma_distance(seen, palette::standard_point), chroma_distance(seen, palette::skin));
  // Outside the inner sphere the x-ray skin is still there, tinting the background.
  const auto edge = view::project(cam, vp, {2.2, 0, 2});
  EXPECT_GT(color_distance(color_at(xray, int(edge->pixel.x), int(edge->pixel.y)), color_at(xray, 2, vp.height / 2)), 0.05);
}

TEST_F(Semantic, BendingOneFingerChangesOnlyItsOwnPixels) {
  auto two_fingers = [](double bend_right) {
    Mesh left = bent_finger(0), right = bent_finger(bend_right);
    for (auto& p : left.positions) p.x -= 1.3;
    for (auto& p : right.positions) p.x += 1.3;
    Scene scene;
    scene.skin.positions = left.positions;
    scene.skin.triangles = left.triangles;
    const int offset = static_cast<int>(left.positions.size());
    scene.skin.positions.insert(scene.skin.positions.end(), right.positions.begin(), right.positions.end());
    for (auto t : right.triangles) scene.skin.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    scene.display.grid = false;
    return scene;
  };
  const Scene straight = two_fingers(0), bent = two_fingers(60);
  const view::Camera cam = view::frame_box(view::bounds_of(straight.skin.positions), view::NamedView::back, vp.aspect());
  const Image a = render(straight, cam, "semantic_fingers_straight"), b = render(bent, cam, "semantic_fingers_bent");
  // The two fingers are separated by the plane x = 0, which projects to the image's middle column.
  const double middle = view::project(cam, vp, {0, 0, 0})->pixel.x;
  std::size_t changed_left = 0, changed_right = 0;
  for (int y = 0; y < vp.height; ++y)
    for (int x = 0; x < vp.width; ++x)
      if (color_distance(color_at(a, x, y), color_at(b, x, y)) > 0.02) ++(x + 0.5 < middle ? changed_left : changed_right);
  EXPECT_EQ(changed_left, 0u);
  EXPECT_GT(changed_right, 500u);
}

}  // namespace
}  // namespace handrig::render::testing
