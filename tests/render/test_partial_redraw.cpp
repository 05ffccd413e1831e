// A drag redraws only the pixels it changes (Renderer::draw_if_changed with DamageRect): the
// picture is the one a full draw() gives, and only a part of the target was drawn.
#include <gtest/gtest.h>

#include "mesh/vertex_changes.h"
#include "render/damage_rect.h"
#include "render/offscreen.h"
#include "render_support.h"
#include "rig_shots.h"
#include "test_scenes.h"
#include "view/camera.h"

namespace handrig::render::testing {
namespace {

TEST(DamageRect, BoundsWhatWasAddedInPixelsAndGivesUpBehindTheEye) {
  // Identity matrices: NDC = world x, y; a 100 x 50 target.
  DamageRect damage(glm::mat4(1.0f), 100, 50);
  EXPECT_TRUE(damage.rect(2).empty());
  damage.add_point({0.0f, 0.0f, 0.0f});
  damage.add_cube({0.5f, -0.5f, 0.0f}, 0.25f);
  const PixelRect r = damage.rect(2);
  EXPECT_EQ(r.x0, 48);  // x = 0 is pixel 50, minus the margin
  EXPECT_EQ(r.x1, 90);  // x = 0.75 is pixel 87.5
  EXPECT_EQ(r.y0, 4);   // y = -0.75 is row 6.25
  EXPECT_EQ(r.y1, 27);  // y = 0 is row 25
  EXPECT_FALSE(damage.all());
  damage.add_point({0.0f, 0.0f, -2.0f});  // beyond the near plane (z < -w)
  EXPECT_TRUE(damage.all());
  const PixelRect all = damage.rect(2);
  EXPECT_EQ(all.area(), 100 * 50);
}

/// The finger rig bent at its PIP, as the editor's scene gives it while the joint is dragged.
struct Drag {
  TestRig rig = load_test_rig(finger_rig_path());
  ui::RigLayers layers{.skin = true, .controls = true, .wrinkles = true, .skeleton = true};
  Scene posed(double pip, std::uint64_t version) {
    Scene scene = shoot(rig, {{"pip", {{"flex", pip}}}}, layers).scene;
    // As the editor places it: under the rest shape, still while the finger bends.
    const Box3 rest = view::bounds_of(rig.loaded.mesh.positions);
    scene.grid.box = std::array<glm::dvec3, 2>{rest.lo, rest.hi};
    scene.skin.topology_version = 1;
    scene.skin.positions_version = version;
    return scene;
  }
};

/// A renderer with its timing on and the camera of the finger's side view, 320 x 240.
class PartialRedraw : public ::testing::Test {
 protected:
  static constexpr int kW = 320, kH = 240;
  Drag drag;
  OffscreenRenderer offscreen;
  Renderer& renderer = offscreen.renderer();
  view::Camera camera = framing(shoot(drag.rig, {}, drag.layers), view::NamedView::side, 4.0 / 3.0);
  void SetUp() override { renderer.set_timing(true); }
};

TEST_F(PartialRedraw, ADraggedJointRedrawsOnlyItsPixelsAndTheFrameEqualsAFullDraw) {
  ASSERT_TRUE(renderer.draw_if_changed(drag.posed(0, 1), camera, kW, kH));
  EXPECT_EQ(renderer.times().drawn_fraction, 1.0) << "the first frame is drawn whole";
  std::uint64_t version = 1;
  for (const double pip : {20.0, 45.0, 30.0}) {
    const Scene scene = drag.posed(pip, ++version);
    ASSERT_TRUE(renderer.draw_if_changed(scene, camera, kW, kH));
    const double fraction = renderer.times().drawn_fraction;
    EXPECT_GT(fraction, 0.0) << "pip " << pip;
    EXPECT_LT(fraction, 0.6) << "pip " << pip << ": more than the bent part was redrawn";
    const Image partial = renderer.capture();
    dump(partial, "partial_redraw_" + std::to_string(static_cast<int>(pip)));
    renderer.draw(scene, camera, kW, kH);
    EXPECT_EQ(renderer.times().drawn_fraction, 1.0);
    const Image full = renderer.capture();
    const Comparison c = compare(partial, full, {.channel_tolerance = 0});
    ASSERT_TRUE(c.same_size);
    EXPECT_EQ(c.differing, 0u) << "pip " << pip << ": the partial frame differs from the full one (largest channel error "
                               << c.max_channel_error << ")";
  }
}

TEST_F(PartialRedraw, TheEditorsListOfMovedVerticesGivesTheFullUploadsPicture) {
  // The scene says which vertices moved since the version the renderer holds (Skin::changed):
  // only those and their neighbours' normals are sent, in runs; the picture is the one a full
  // upload of the same positions gives. A hint from another version than the one held is ignored.
  Scene last = drag.posed(0, 1);
  ASSERT_TRUE(renderer.draw_if_changed(last, camera, kW, kH));
  std::uint64_t version = 1;
  for (const double pip : {20.0, 45.0, 30.0}) {
    Scene scene = drag.posed(pip, ++version);
    // Every third moved vertex takes its new place (fewer than an eighth of them: the normals
    // are renewed where they moved, not everywhere), the others stay.
    std::vector<std::uint32_t> moved;
    changed_vertices(last.skin.positions, scene.skin.positions, moved);
    std::vector<glm::dvec3> next = last.skin.positions;
    for (std::size_t k = 0; k < moved.size() && k / 3 < next.size() / 10; k += 3) next[moved[k]] = scene.skin.positions[moved[k]];
    scene.skin.positions = next;
    changed_vertices(last.skin.positions, scene.skin.positions, scene.skin.changed);
    ASSERT_FALSE(scene.skin.changed.empty());
    const int runs_before = renderer.uploads().positions_in_runs;
    scene.skin.changed_since = pip == 30.0 ? 99 : version - 1;  // the last: a version never drawn
    ASSERT_TRUE(renderer.draw_if_changed(scene, camera, kW, kH));
    EXPECT_LT(renderer.times().drawn_fraction, 0.6) << "pip " << pip;
    EXPECT_EQ(renderer.uploads().positions_in_runs, runs_before + 1) << "pip " << pip << ": sent whole";
    const Image partial = renderer.capture();
    Scene whole = scene;
    whole.skin.changed_since = 0;
    whole.skin.changed.clear();
    whole.skin.positions_version = 0;  // unknown: everything is sent again
    renderer.draw(whole, camera, kW, kH);
    const Comparison c = compare(partial, renderer.capture(), {.channel_tolerance = 0});
    ASSERT_TRUE(c.same_size);
    EXPECT_EQ(c.differing, 0u) << "pip " << pip << ": the hinted upload differs from a full one (largest channel error "
                               << c.max_channel_error << ")";
    // Back to the hinted scene's version, as the next frame's hint expects.
    renderer.draw(scene, camera, kW, kH);
    last = std::move(scene);
  }
}

TEST_F(PartialRedraw, ACameraMoveOrAHeatChangeRedrawsEverything) {
  camera = framing(shoot(drag.rig, {}, drag.layers), view::NamedView::side, 1.0);
  Scene scene = drag.posed(10, 1);
  renderer.draw_if_changed(scene, camera, 96, 96);
  camera.orbit(3, 0);
  scene = drag.posed(12, 2);
  ASSERT_TRUE(renderer.draw_if_changed(scene, camera, 96, 96));
  EXPECT_EQ(renderer.times().drawn_fraction, 1.0);
  scene.skin.heat.assign(scene.skin.positions.size(), 0.5f);
  scene.display.heat = true;
  scene.skin.positions_version = 3;
  ASSERT_TRUE(renderer.draw_if_changed(scene, camera, 96, 96));
  EXPECT_EQ(renderer.times().drawn_fraction, 1.0) << "the display changed";
  scene.skin.heat.assign(scene.skin.positions.size(), 0.7f);
  scene.skin.positions_version = 4;
  ASSERT_TRUE(renderer.draw_if_changed(scene, camera, 96, 96));
  EXPECT_EQ(renderer.times().drawn_fraction, 1.0) << "every vertex's heat changed";
}

}  // namespace
}  // namespace handrig::render::testing
