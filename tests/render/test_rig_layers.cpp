// The cage and "points in no wrinkle" layers: as data (the cage's 8 corners and 12 edges; flags on
// exactly the points no wrinkle uses) and as pictures that do not trust the goldens (a cage edge's
// projected midpoint is drawn in the cage colour; a flagged point has a magenta ring round it, and
// nothing is magenta without the layer).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/palette.h"
#include "render_support.h"
#include "rig_shots.h"
#include "ui/rig_scene.h"
#include "view/projection.h"

namespace handrig::render::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// The finger rig with two points taken out of every wrinkle, so that the flag has something to show.
struct FingerWithStrays {
  TestRig rig = load_test_rig(finger_rig_path());
  Rig edited = rig.loaded.rig;
  std::vector<int> strays;

  FingerWithStrays() {
    for (const Wrinkle& w : edited.wrinkles)
      for (int id : w.influenced_points)
        if (strays.size() < 2 && std::find(strays.begin(), strays.end(), id) == strays.end() &&
            !std::any_of(edited.wrinkles.begin(), edited.wrinkles.end(), [&](const Wrinkle& o) {
              return std::find(o.wrinkle_points.begin(), o.wrinkle_points.end(), id) != o.wrinkle_points.end() ||
                     o.inflation_point == id;
            }))
          strays.push_back(id);
    for (Wrinkle& w : edited.wrinkles)
      std::erase_if(w.influenced_points, [&](int id) { return std::find(strays.begin(), strays.end(), id) != strays.end(); });
  }

  /// The posed finger's picture with `layers`, flags computed on the edited rig.
  Scene scene(const ui::PosedRig& posed, const ui::RigLayers& layers) const {
    Scene s;
    const auto sizes = ui::OverlaySizes::for_diagonal(view::bounds_of(rig.loaded.mesh.positions).diagonal());
    ui::build_rig_scene(edited, rig.loaded.mesh, posed.view(), {}, layers, sizes, s);
    s.display.grid = false;
    return s;
  }
};

bool reads_as_flag(const Rgb& c) {
  return chroma_distance(c, palette::flag) < 0.05 && color_distance(c, palette::flag) < 0.25;
}

TEST(RigLayers, TheCageHasTheDeformersEightCornersAndTwelveEdges) {
  const TestRig rig = load_test_rig(finger_rig_path());
  const RigShot shot = shoot(rig, finger_bent_pose(), {.skin = false, .cage = true});
  const Cage& cage = shot.scene.cage;
  const auto nodes = rig.deformer->deformer().nodes();
  ASSERT_EQ(cage.corners.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(cage.corners[i], nodes[i]);
  ASSERT_EQ(cage.edges.size(), 12u);
  for (const auto& [a, b] : cage.edges) {
    const glm::dvec3 d = cage.corners[b] - cage.corners[a];
    EXPECT_EQ((d.x != 0) + (d.y != 0) + (d.z != 0), 1) << a << "-" << b << " is not along an axis";
  }
  EXPECT_TRUE(shot.scene.display.overlays);
  EXPECT_TRUE(shot.scene.spheres.empty());
  EXPECT_TRUE(shoot(rig, {}, {}).scene.cage.corners.empty());
}

TEST(RigLayers, ExactlyThePointsInNoWrinkleAreFlagged) {
  const FingerWithStrays f;
  ASSERT_EQ(f.strays.size(), 2u);
  std::vector<bool> none;
  ui::points_in_no_wrinkle(f.rig.loaded.rig, none);
  const auto original_strays = std::count(none.begin(), none.end(), true);
  const ui::PosedRig posed = ui::pose_rig(*f.rig.deformer, f.rig.loaded.rig.skeleton.rest_angles());

  const Scene all = f.scene(posed, {.skin = false, .controls = true, .unassigned = true});
  ASSERT_EQ(all.spheres.size(), f.edited.points.size());
  int flagged = 0;
  for (std::size_t k = 0; k < all.spheres.size(); ++k) {
    const int id = f.edited.points[k].id;
    const bool stray = std::find(f.strays.begin(), f.strays.end(), id) != f.strays.end();
    if (stray) {
      EXPECT_TRUE(all.spheres[k].flagged) << id;
    }
    flagged += all.spheres[k].flagged;
  }
  EXPECT_EQ(flagged, original_strays + 2);

  const Scene only = f.scene(posed, {.skin = false, .unassigned = true});
  EXPECT_EQ(static_cast<int>(only.spheres.size()), flagged);
  EXPECT_TRUE(std::all_of(only.spheres.begin(), only.spheres.end(), [](const Sphere& s) { return s.flagged; }));
  const Scene plain = f.scene(posed, {.skin = false, .controls = true});
  EXPECT_TRUE(std::none_of(plain.spheres.begin(), plain.spheres.end(), [](const Sphere& s) { return s.flagged; }));
}

class RigLayerPictures : public RenderSuite<RigLayerPictures> {
 protected:
  RigLayerPictures() { vp = {640, 480}; }
};

TEST_F(RigLayerPictures, ACageEdgesMidpointIsDrawnInTheCageColour) {
  const TestRig rig = load_test_rig(finger_rig_path());
  RigShot shot = shoot(rig, {}, {.skin = false, .cage = true});
  shot.scene.display.grid = false;
  const view::Camera cam =
      view::frame_box(view::bounds_of(shot.scene.cage.corners), view::NamedView::three_quarter, vp.aspect());
  const Image image = render(shot.scene, cam, "rig_layers_cage");
  Scene empty;
  empty.display = shot.scene.display;
  const Image background = render(empty, cam, "rig_layers_no_cage");
  int checked = 0;
  for (const auto& [a, b] : shot.scene.cage.edges) {
    const auto at = view::project(cam, vp, 0.5 * (shot.scene.cage.corners[a] + shot.scene.cage.corners[b]));
    ASSERT_TRUE(at);
    // Within a pixel of the midpoint (the edge is a couple of pixels wide) one reads as the cage:
    // much nearer its colour than the background there, and brighter.
    double best = 1e9;
    Rgb c, bg;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = static_cast<int>(at->pixel.x) + dx, y = static_cast<int>(at->pixel.y) + dy;
        if (const double d = chroma_distance(color_at(image, x, y), palette::cage); d < best)
          best = d, c = color_at(image, x, y), bg = color_at(background, x, y);
      }
    EXPECT_LT(best, 0.4 * chroma_distance(bg, palette::cage)) << "edge " << a << "-" << b;
    EXPECT_GT(c.r + c.g + c.b, bg.r + bg.g + bg.b + 0.1) << "edge " << a << "-" << b << " is not lit like the cage";
    ++checked;
  }
  EXPECT_EQ(checked, 12);
}

TEST_F(RigLayerPictures, APointInNoWrinkleIsRingedInMagentaAndNothingElseIs) {
  const FingerWithStrays f;
  const ui::PosedRig posed = ui::pose_rig(*f.rig.deformer, f.rig.loaded.rig.skeleton.rest_angles());
  const Scene flagged = f.scene(posed, {.skin = false, .unassigned = true});
  const Scene plain = f.scene(posed, {.skin = false, .controls = true});
  const view::Camera cam = view::frame_box(view::bounds_of(posed.skin), view::NamedView::three_quarter, vp.aspect());
  const Image with_rings = render(flagged, cam, "rig_layers_unassigned");
  const Image without = render(plain, cam, "rig_layers_controls");

  const auto magenta = [](const Rgb& c) { return reads_as_flag(c); };
  EXPECT_EQ(find_blob(without, magenta).count, 0u);
  int rings = 0;
  for (const Sphere& s : flagged.spheres) {
    const auto at = view::project(cam, vp, s.center);
    ASSERT_TRUE(at);
    const double radius_px = s.radius / at->depth / std::tan(cam.fov_y_deg * kPi / 360) * vp.height / 2;
    // Half the samples round the ring at 1.5 radii must be magenta (neighbours may cover the rest).
    int hits = 0;
    for (int i = 0; i < 16; ++i) {
      const double a = 2 * kPi * i / 16;
      const int x = static_cast<int>(at->pixel.x + 1.5 * radius_px * std::cos(a));
      const int y = static_cast<int>(at->pixel.y + 1.5 * radius_px * std::sin(a));
      if (x >= 0 && y >= 0 && x < vp.width && y < vp.height) hits += reads_as_flag(color_at(with_rings, x, y));
    }
    EXPECT_GE(hits, 8) << "sphere at pixel (" << at->pixel.x << ", " << at->pixel.y << "), radius " << radius_px;
    // Its own colour at its centre, inside the ring.
    EXPECT_TRUE(reads_as(color_at(with_rings, static_cast<int>(at->pixel.x), static_cast<int>(at->pixel.y)), s.kind));
    ++rings;
  }
  EXPECT_GE(rings, 2);
}

}  // namespace
}  // namespace handrig::render::testing
