// Checks of rig pictures that do not trust the goldens: every visible control point's sphere covers
// the pixel its centre projects to, in its kind's colour; the heat map of a point is hottest
// around the point's nearest vertex and neutral where the point has no influence (on the hand:
// on the other fingers); posing moves the
// posed part's pixels and leaves the rest where it was (the finger's base; the hand's other fingers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "dffd/box3.h"
#include "mesh/normals.h"
#include "render/offscreen.h"
#include "render_support.h"
#include "rig/bone_layout.h"
#include "rig/digit_gap_layers.h"
#include "rig_shots.h"
#include "view/projection.h"
#include "view/surface_picker.h"

namespace handrig::render::testing {
namespace {

class RigSemantic : public RenderSuite<RigSemantic> {
 protected:
  RigSemantic() { vp = {640, 480}; }
};

/// Distance along `ray` to its first hit on the sphere, or nullopt when it misses.
std::optional<double> sphere_hit(const view::Ray& ray, const Sphere& s) {
  const glm::dvec3 oc = ray.origin - s.center;
  const double b = glm::dot(oc, ray.direction), c = glm::dot(oc, oc) - s.radius * s.radius, disc = b * b - c;
  if (disc < 0) return std::nullopt;
  return -b - std::sqrt(disc);
}

/// Number of pixels in the (2r+1)^2 patch around `p` that differ between `a` and `b`.
int changed_in_patch(const Image& a, const Image& b, const view::Pixel& p, int r, double threshold = 0.02) {
  int n = 0;
  for (int y = int(p.y) - r; y <= int(p.y) + r; ++y)
    for (int x = int(p.x) - r; x <= int(p.x) + r; ++x)
      if (x >= 0 && y >= 0 && x < a.width && y < a.height &&
          color_distance(color_at(a, x, y), color_at(b, x, y)) > threshold)
        ++n;
  return n;
}

TEST_F(RigSemantic, EveryVisibleControlSphereCoversItsCentresPixelInItsKindsColour) {
  const TestRig rig = load_test_rig(finger_rig_path());
  RigShot shot = shoot(rig, finger_bent_pose(), {.controls = true});
  shot.scene.display.grid = false;
  const view::SurfacePicker skin(shot.posed.skin, rig.loaded.mesh.triangles);
  int checked[3] = {0, 0, 0};
  for (const view::NamedView v : {view::NamedView::three_quarter, view::NamedView::palm, view::NamedView::side}) {
    const view::Camera cam = framing(shot, v, vp.aspect());
    const Image image = render(shot.scene, cam, "rig_semantic_controls_" + view::to_string(v));
    for (std::size_t k = 0; k < shot.scene.spheres.size(); ++k) {
      const Sphere& s = shot.scene.spheres[k];
      const auto at = view::project(cam, vp, s.center);
      ASSERT_TRUE(at);
      const int x = static_cast<int>(at->pixel.x), y = static_cast<int>(at->pixel.y);
      const view::Ray ray = view::pixel_ray(cam, vp, view::pixel_center(x, y));
      const auto mine = sphere_hit(ray, s);
      ASSERT_TRUE(mine) << "the ray through sphere " << k << "'s centre pixel misses it";
      // Skip spheres hidden at that pixel by the skin or by another sphere.
      if (const auto hit = skin.first_hit(ray); hit && hit->distance < *mine) continue;
      bool covered = false;
      for (std::size_t o = 0; o < shot.scene.spheres.size() && !covered; ++o)
        if (const auto t = sphere_hit(ray, shot.scene.spheres[o]); o != k && t && *t < *mine) covered = true;
      if (covered) continue;
      ++checked[static_cast<int>(rig.loaded.rig.points[k].kind)];
      EXPECT_TRUE(reads_as(color_at(image, x, y), s.kind))
          << "control point " << rig.loaded.rig.points[k].id << " in the " << view::to_string(v) << " view, pixel ("
          << x << ", " << y << ")";
    }
  }
  EXPECT_GE(checked[static_cast<int>(PointKind::Standard)], 100);
  EXPECT_GE(checked[static_cast<int>(PointKind::Constraint)], 20);
  EXPECT_GE(checked[static_cast<int>(PointKind::Inflation)], 1);
}

/// Distance in pixels from `p` to the segment a-b.
double to_segment(const view::Pixel& p, const view::Pixel& a, const view::Pixel& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

TEST_F(RigSemantic, TheSelectionHighlightsExactlyTheSelectedPointWrinkleAndJoint) {
  const TestRig rig = load_test_rig(finger_rig_path());
  const Rig& r = rig.loaded.rig;
  const ui::RigLayers overlay{.skin = false, .controls = true, .wrinkles = true, .skeleton = true};
  RigShot plain = shoot(rig, finger_bent_pose(), overlay);
  RigShot picked = shoot(rig, finger_bent_pose(), overlay, {.points = {149}, .wrinkle = "pip", .joint = "pip"});
  plain.scene.display.grid = picked.scene.display.grid = false;
  const view::Camera cam = framing(plain, view::NamedView::three_quarter, vp.aspect());
  const Image a = render(plain.scene, cam, "rig_semantic_unselected"), b = render(picked.scene, cam, "rig_semantic_selected");

  const auto px = [&](const glm::dvec3& p) { return view::project(cam, vp, p)->pixel; };
  const view::Pixel point = px(picked.posed.controls.positions[*r.point_index(149)]);
  const view::Pixel joint = px(picked.posed.joint_centres[*r.skeleton.find("pip")]);
  std::vector<view::Pixel> line;  // the pip wrinkle's closed line
  for (const int id : r.wrinkles[*r.wrinkle_index("pip")].wrinkle_points)
    line.push_back(px(picked.posed.controls.positions[*r.point_index(id)]));
  const double reach = 12;  // pixels: a selected sphere's or tube's extent and its gold rim
  int near_point = 0, near_joint = 0, near_line = 0, elsewhere = 0;
  for (int y = 0; y < vp.height; ++y)
    for (int x = 0; x < vp.width; ++x) {
      if (color_distance(color_at(a, x, y), color_at(b, x, y)) <= 0.05) continue;
      const view::Pixel p = view::pixel_center(x, y);
      double to_line = INFINITY;
      for (std::size_t i = 0; i < line.size(); ++i) to_line = std::min(to_line, to_segment(p, line[i], line[(i + 1) % line.size()]));
      const bool by_point = std::hypot(p.x - point.x, p.y - point.y) < reach;
      const bool by_joint = std::hypot(p.x - joint.x, p.y - joint.y) < reach;
      near_point += by_point, near_joint += by_joint, near_line += to_line < reach;
      elsewhere += !by_point && !by_joint && to_line >= reach;
    }
  EXPECT_GT(near_point, 10);
  EXPECT_GT(near_joint, 10);
  EXPECT_GT(near_line, 50);
  EXPECT_EQ(elsewhere, 0);
}

TEST_F(RigSemantic, TheHeatMapIsHottestAtThePointsNearestVertexAndNeutralWhereItHasNoInfluence) {
  const int point = 149;  // a standard point over the back of the finger, between the joints
  const TestRig rig = load_test_rig(finger_rig_path());
  RigShot shot = shoot(rig, {}, {.heat_point = point});
  shot.scene.display.grid = false;
  const view::Camera cam = framing(shot, view::NamedView::back, vp.aspect());
  const Image image = render(shot.scene, cam, "rig_semantic_heat");
  const Mesh& mesh = rig.loaded.mesh;

  const glm::dvec3 p = rig.loaded.rig.points[*rig.loaded.rig.point_index(point)].position;
  std::size_t nearest = 0;
  for (std::size_t v = 1; v < mesh.positions.size(); ++v)
    if (glm::distance(mesh.positions[v], p) < glm::distance(mesh.positions[nearest], p)) nearest = v;
  const auto peak = view::project(cam, vp, mesh.positions[nearest]);
  ASSERT_TRUE(peak);

  // The hottest 0.5% of the image's pixels (by the ramp's hue) sit around the nearest vertex.
  std::vector<std::pair<double, view::Pixel>> hot;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (const double h = ramp_hue(color_at(image, x, y)); !std::isnan(h)) hot.push_back({h, {x + 0.5, y + 0.5}});
  const std::size_t top = static_cast<std::size_t>(image.width) * image.height / 200;
  ASSERT_GT(hot.size(), 4 * top);
  std::partial_sort(hot.begin(), hot.begin() + top, hot.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < top; ++i) sx += hot[i].second.x, sy += hot[i].second.y;
  const double px_per_cm = glm::distance({peak->pixel.x, peak->pixel.y, 0}, [&] {
    const auto q = view::project(cam, vp, mesh.positions[nearest] + cam.right());
    return glm::dvec3{q->pixel.x, q->pixel.y, 0};
  }());
  // Within one edge of the mesh (0.5 cm): the point floats 0.3 cm off the skin, so the largest
  // coordinate may sit on a neighbour of the nearest vertex.
  EXPECT_LT(std::hypot(sx / top - peak->pixel.x, sy / top - peak->pixel.y), 0.5 * px_per_cm);

  // Vertices facing the camera whose whole one-ring has heat 0 show the neutral skin.
  const std::vector<float>& heat = shot.posed.heat;
  std::vector<bool> cold(mesh.positions.size(), true);
  for (const auto& t : mesh.triangles)
    if (heat[t[0]] > 0 || heat[t[1]] > 0 || heat[t[2]] > 0) cold[t[0]] = cold[t[1]] = cold[t[2]] = false;
  int checked = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::dvec3& x = mesh.positions[v];
    if (!cold[v] || x.z < 0.9) continue;  // the back of the finger faces the back view (+z)
    const auto s = view::project(cam, vp, x);
    ++checked;
    EXPECT_TRUE(std::isnan(ramp_hue(color_at(image, int(s->pixel.x), int(s->pixel.y)))))
        << "vertex " << v << " has no heat but its pixel is on the ramp";
  }
  EXPECT_GE(checked, 20);
}

/// On the bundled hand, the heat map of a standard point over the back of the index finger's middle
/// phalanx: no vertex of another digit has any heat (the gap layers cut them off), and their
/// pixels facing the camera show the neutral skin.
TEST_F(RigSemantic, TheHandsHeatMapOfAnIndexPointIsColdOnTheOtherFingers) {
  if (!std::filesystem::exists(hand_rig_path())) GTEST_SKIP() << hand_rig_path() << " does not exist yet";
  const TestRig rig = load_test_rig(hand_rig_path());
  const Rig& r = rig.loaded.rig;
  const Mesh& mesh = rig.loaded.mesh;
  const Wrinkle& dip = r.wrinkles[*r.wrinkle_index("index_dip")];
  const glm::dvec3 mid = (r.skeleton.joint(*r.skeleton.find("index_pip")).center + r.skeleton.joint(*r.skeleton.find("index_dip")).center) * 0.5;
  // The standard point nearest the back (+z) of the middle phalanx that no wrinkle of the DIP moves.
  int point = -1;
  double best = 1e9;
  for (const RigPoint& p : r.points) {
    if (p.kind != PointKind::Standard || std::count(dip.influenced_points.begin(), dip.influenced_points.end(), p.id)) continue;
    const double d = glm::distance(p.position, mid + glm::dvec3{0, 0, 1});
    if (d < best) best = d, point = p.id;
  }
  ASSERT_GE(point, 0);
  RigShot shot = shoot(rig, {}, {.heat_point = point});
  shot.scene.display.grid = false;
  const view::Camera cam = framing(shot, view::NamedView::back, vp.aspect());
  const Image image = render(shot.scene, cam, "rig_semantic_hand_heat");

  const std::vector<int> digit = vertex_digits(r.skeleton, bone_layout(mesh.positions, r.skeleton));
  const int index = *r.skeleton.find("index_cmc");
  const std::vector<float>& heat = shot.posed.heat;
  std::vector<bool> cold(mesh.positions.size(), true);
  for (const auto& t : mesh.triangles)
    if (heat[t[0]] > 0 || heat[t[1]] > 0 || heat[t[2]] > 0) cold[t[0]] = cold[t[1]] = cold[t[2]] = false;
  const std::vector<glm::dvec3> normals = vertex_normals(mesh.positions, mesh.triangles);
  int others = 0, warm = 0, checked = 0, on_ramp = 0, on_index = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    if (digit[v] == index && heat[v] > 0) ++on_index;
    if (digit[v] < 0 || digit[v] == index) continue;
    ++others;
    warm += heat[v] > 0;
    if (!cold[v] || normals[v].z < 0.8) continue;  // facing the back view's camera (+z)
    const auto s = view::project(cam, vp, mesh.positions[v]);
    ++checked;
    on_ramp += !std::isnan(ramp_hue(color_at(image, int(s->pixel.x), int(s->pixel.y))));
  }
  EXPECT_GT(on_index, 50) << "the point heats its own finger";
  EXPECT_GT(others, 5000);
  EXPECT_EQ(warm, 0) << "vertices of other digits with heat";
  EXPECT_GT(checked, 500);
  EXPECT_EQ(on_ramp, 0) << "of " << checked << " cold pixels of other digits facing the camera";
}

TEST_F(RigSemantic, BendingTheFingerMovesItsPixelsAndLeavesItsBaseWhereItWas) {
  const TestRig rig = load_test_rig(finger_rig_path());
  RigShot rest = shoot(rig, {}, {}), bent = shoot(rig, finger_bent_pose(), {});
  rest.scene.display.grid = bent.scene.display.grid = false;
  Box3 box = view::bounds_of(rest.posed.skin);
  for (const glm::dvec3& p : bent.posed.skin) box.extend(p);
  const view::Camera cam = view::frame_box(box, view::NamedView::side, vp.aspect());
  const Image a = render(rest.scene, cam, "rig_semantic_finger_rest"), b = render(bent.scene, cam, "rig_semantic_finger_bent");

  // The base (rest vertices below y = 0, 2 cm under the mcp joint; DFFD leaves those up to y = 0.5
  // where they are, and their normals) keeps its pixels: nothing changes in the box around its
  // projection, below its top. The curled tip may come down beside it, but not into it.
  double left = vp.width, right = 0;
  for (const glm::dvec3& p : rest.posed.skin)
    if (p.y < 0) {
      const double x = view::project(cam, vp, p)->pixel.x;
      left = std::min(left, x - 2), right = std::max(right, x + 2);
    }
  const double base_row = view::project(cam, vp, {0, 0, 0})->pixel.y;
  std::size_t base_pixels = 0, base_changed = 0, changed = 0;
  for (int y = 0; y < vp.height; ++y)
    for (int x = 0; x < vp.width; ++x) {
      const bool in_base = y + 0.5 > base_row && x + 0.5 > left && x + 0.5 < right;
      const bool differs = color_distance(color_at(a, x, y), color_at(b, x, y)) > 0.02;
      base_pixels += in_base;
      base_changed += in_base && differs;
      changed += differs;
    }
  EXPECT_GT(base_pixels, 2000u);
  EXPECT_EQ(base_changed, 0u);
  EXPECT_GT(changed, 5000u);
  // The fingertip left its rest pixels: they went from skin to background.
  const auto tip = view::project(cam, vp, {0, 8.5, 0});
  EXPECT_EQ(changed_in_patch(a, b, tip->pixel, 3), 49);
}

// Curling the bundled hand's index finger (MCP 80, PIP 95, DIP 60) changes no pixel round the other
// fingers' PIP and DIP joints or the thumb's IP; the index tip leaves its own.
TEST_F(RigSemantic, CurlingTheHandsIndexFingerLeavesTheOtherFingersPixelsAlone) {
  if (!std::filesystem::exists(hand_rig_path())) GTEST_SKIP() << hand_rig_path() << " does not exist yet";
  const TestRig rig = load_test_rig(hand_rig_path());
  const PoseAngles curl{{"index_mcp", {{"flex", 80}}}, {"index_pip", {{"flex", 95}}}, {"index_dip", {{"flex", 60}}}};
  RigShot rest = shoot(rig, {}, {}), curled = shoot(rig, curl, {});
  rest.scene.display.grid = curled.scene.display.grid = false;
  const view::Camera cam = framing(rest, view::NamedView::back, vp.aspect());
  const Image a = render(rest.scene, cam, "rig_semantic_hand_rest"), b = render(curled.scene, cam, "rig_semantic_hand_index");

  const handrig::Skeleton& skeleton = rig.loaded.rig.skeleton;
  const auto joint_pixel = [&](const std::string& name) {
    const auto j = skeleton.find(name);
    EXPECT_TRUE(j) << "the hand has no joint " << name;
    return view::project(cam, vp, skeleton.joint(j.value_or(0)).center)->pixel;
  };
  for (const char* joint : {"middle_pip", "middle_dip", "ring_pip", "ring_dip", "pinky_pip", "pinky_dip", "thumb_ip"})
    EXPECT_EQ(changed_in_patch(a, b, joint_pixel(joint), 3), 0) << "pixels around " << joint << " changed";
  EXPECT_GT(changed_in_patch(a, b, joint_pixel("index_dip"), 3), 40) << "the index finger's tip did not move";
}

}  // namespace
}  // namespace handrig::render::testing
