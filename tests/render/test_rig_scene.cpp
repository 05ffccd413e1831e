// ui::build_rig_scene as plain data (no GL): what the finger rig's picture holds for each layer,
// the selection flags, inflation sizes following the weight, sizes checked, and a second frame
// into the same Scene reusing its storage.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dffd/error.h"
#include "rig_shots.h"
#include "ui/heat_map.h"
#include "ui/rig_scene.h"

namespace handrig::render::testing {
namespace {

const ui::RigLayers kEverything{.skin = true, .wireframe = true, .controls = true, .wrinkles = true, .skeleton = true};

TEST(RigScene, HoldsEveryLayerOfTheFingerRig) {
  const TestRig rig = load_test_rig(finger_rig_path());
  const RigShot shot = shoot(rig, finger_bent_pose(), kEverything, {.points = {149, 163}, .wrinkle = "pip", .joint = "pip"});
  const Rig& r = rig.loaded.rig;
  const Scene& s = shot.scene;

  EXPECT_EQ(s.skin.positions, shot.posed.skin);
  EXPECT_EQ(s.skin.triangles, rig.loaded.mesh.triangles);
  EXPECT_TRUE(s.skin.heat.empty());
  EXPECT_TRUE(s.display.skin && s.display.wireframe && s.display.overlays);
  EXPECT_FALSE(s.display.heat || s.display.xray);

  ASSERT_EQ(s.spheres.size(), r.points.size());
  for (std::size_t k = 0; k < r.points.size(); ++k) {
    EXPECT_EQ(s.spheres[k].center, shot.posed.controls.positions[k]);
    EXPECT_EQ(s.spheres[k].selected, r.points[k].id == 149 || r.points[k].id == 163) << r.points[k].id;
    const SphereKind want = r.points[k].kind == PointKind::Constraint  ? SphereKind::constraint
                            : r.points[k].kind == PointKind::Inflation ? SphereKind::inflation
                                                                       : SphereKind::standard;
    EXPECT_EQ(s.spheres[k].kind, want) << r.points[k].id;
  }

  ASSERT_EQ(s.polylines.size(), 2u);  // mcp and pip, both closed lines of 8 points, axis points 0 and 4
  for (std::size_t w = 0; w < 2; ++w) {
    const Polyline& line = s.polylines[w];
    EXPECT_TRUE(line.closed);
    ASSERT_EQ(line.points.size(), 8u);
    EXPECT_EQ(line.points[0], shot.posed.controls.positions[*r.point_index(r.wrinkles[w].wrinkle_points[0])]);
    EXPECT_EQ(line.marked, (std::vector<int>{0, 4}));
    EXPECT_EQ(line.selected, r.wrinkles[w].name == "pip");
  }

  EXPECT_EQ(s.skeleton.joints, shot.posed.joint_centres);
  EXPECT_EQ(s.skeleton.parents, (std::vector<int>{-1, 0}));
  EXPECT_EQ(s.skeleton.selected, 1);
  // The bent mcp carries the pip centre (0, 5, 0) round the mcp centre (0, 2, 0) by 45 degrees
  // towards -z.
  EXPECT_NEAR(s.skeleton.joints[1].y, 2 + 3 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(s.skeleton.joints[1].z, -3 * std::sqrt(0.5), 1e-12);
}

TEST(RigScene, SizesFollowTheMeshAndAnInflationPointGrowsWithItsWeight) {
  const TestRig rig = load_test_rig(finger_rig_path());
  const int inflation = *rig.loaded.rig.point_index(218);
  const RigShot rest = shoot(rig, {}, kEverything), bent = shoot(rig, {{"pip", {{"flex", 90}}}}, kEverything);
  const ui::OverlaySizes sizes = ui::OverlaySizes::for_diagonal(view::bounds_of(rig.loaded.mesh.positions).diagonal());
  EXPECT_DOUBLE_EQ(rest.scene.spheres[0].radius, sizes.point_radius);
  EXPECT_DOUBLE_EQ(rest.scene.skeleton.joint_radius, sizes.joint_radius);
  EXPECT_DOUBLE_EQ(rest.scene.polylines[0].radius, sizes.line_radius);
  // The curve [[0, 1], [90, 4]]: weight 1 at rest, 4 at 90 degrees.
  EXPECT_DOUBLE_EQ(rest.scene.spheres[inflation].radius, sizes.point_radius);
  EXPECT_NEAR(bent.scene.spheres[inflation].radius, sizes.point_radius * std::cbrt(4.0), 1e-12);
}

TEST(RigScene, LayersThatAreOffLeaveTheirListsEmptyAndHeatNeedsItsValues) {
  const TestRig rig = load_test_rig(finger_rig_path());
  const RigShot skin_only = shoot(rig, {}, {});
  EXPECT_TRUE(skin_only.scene.spheres.empty() && skin_only.scene.polylines.empty());
  EXPECT_TRUE(skin_only.scene.skeleton.joints.empty());
  EXPECT_FALSE(skin_only.scene.display.overlays || skin_only.scene.display.heat);

  const RigShot heat = shoot(rig, {}, {.heat_point = 149});
  ASSERT_EQ(heat.scene.skin.heat.size(), rig.loaded.mesh.positions.size());
  EXPECT_TRUE(heat.scene.display.heat);
  EXPECT_EQ(*std::max_element(heat.scene.skin.heat.begin(), heat.scene.skin.heat.end()), 1.0f);
  EXPECT_EQ(*std::min_element(heat.scene.skin.heat.begin(), heat.scene.skin.heat.end()), 0.0f);
  EXPECT_THROW(shoot(rig, {}, {.heat_point = 9999}), InputError);
}

TEST(RigScene, TheHeatOfAPointIsItsSibsonCoordinateOverTheLargest) {
  const TestRig rig = load_test_rig(finger_rig_path());
  const Deformer& d = rig.deformer->deformer();
  const int k = *rig.loaded.rig.point_index(149);
  std::vector<float> heat;
  ui::heat_of_control(d, k, heat);
  double peak = 0;
  for (const Influence& i : d.region_of_influence(k)) peak = std::max(peak, i.u);
  for (std::size_t v = 0; v < heat.size(); ++v) {
    double u = 0;
    for (const NeighborWeight& e : d.row(static_cast<int>(v)))
      if (e.id == d.node_of_control(k)) u = e.u;
    EXPECT_NEAR(heat[v], u / peak, 1e-6) << "vertex " << v;
  }
}

TEST(RigScene, ASecondFrameReusesTheScenesStorage) {
  const TestRig rig = load_test_rig(finger_rig_path());
  const ui::PosedRig a = ui::pose_rig(*rig.deformer, rig.loaded.rig.skeleton.rest_angles());
  const ui::PosedRig b = ui::pose_rig(
      *rig.deformer, resolve_pose(rig.loaded.rig.skeleton, finger_bent_pose(), "test").angles);
  const ui::OverlaySizes sizes = ui::OverlaySizes::for_diagonal(10);
  Scene scene;
  ui::RigFrameView frame = a.view();
  frame.topology_version = 7;
  frame.positions_version = 1;
  ui::build_rig_scene(rig.loaded.rig, rig.loaded.mesh, frame, {}, kEverything, sizes, scene);
  const void* storage[] = {scene.skin.positions.data(), scene.skin.triangles.data(), scene.spheres.data(),
                           scene.polylines.data(), scene.polylines[0].points.data(), scene.skeleton.joints.data()};
  frame = b.view();
  frame.topology_version = 7;
  frame.positions_version = 2;
  ui::build_rig_scene(rig.loaded.rig, rig.loaded.mesh, frame, {}, kEverything, sizes, scene);
  const void* again[] = {scene.skin.positions.data(), scene.skin.triangles.data(), scene.spheres.data(),
                         scene.polylines.data(), scene.polylines[0].points.data(), scene.skeleton.joints.data()};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(storage[i], again[i]) << "buffer " << i << " was reallocated";
  EXPECT_EQ(scene.skin.positions, b.skin);
  EXPECT_EQ(scene.skin.topology_version, 7u);
  EXPECT_EQ(scene.skin.positions_version, 2u);
}

TEST(RigScene, AFrameOfTheWrongSizeIsRefused) {
  const TestRig rig = load_test_rig(finger_rig_path());
  const ui::PosedRig posed = ui::pose_rig(*rig.deformer, rig.loaded.rig.skeleton.rest_angles());
  ui::RigFrameView frame = posed.view();
  frame.skin = frame.skin.subspan(1);
  Scene scene;
  EXPECT_THROW(ui::build_rig_scene(rig.loaded.rig, rig.loaded.mesh, frame, {}, {}, ui::OverlaySizes::for_diagonal(1), scene),
               std::invalid_argument);
}

}  // namespace
}  // namespace handrig::render::testing
