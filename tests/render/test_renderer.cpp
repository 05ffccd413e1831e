// The renderer's bookkeeping and its parts that need no GL: uploads only of what changed, shader
// errors that name the file, vertex normals, overlay instances, PNG files, the image comparison.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dffd/error.h"
#include "image_compare.h"
#include "mesh/primitives.h"
#include "render/closed_surface.h"
#include "render/offscreen.h"
#include "render/overlay_instances.h"
#include "render/vertex_normals.h"
#include "render_support.h"
#include "support/temp_dir.h"
#include "test_scenes.h"

namespace handrig::render::testing {
namespace {

namespace fs = std::filesystem;

TEST(Renderer, UploadsTheTopologyOnceAndPositionsOnlyWhenTheirVersionChanges) {
  OffscreenRenderer r;
  Scene scene = finger_scene(10);
  const view::Camera cam = view::frame_box(view::bounds_of(bent_finger(10).positions), view::NamedView::back, 1.0);
  const Image first = r.render(scene, cam, 64, 64);
  EXPECT_EQ(r.renderer().uploads().topology, 1);
  EXPECT_EQ(r.renderer().uploads().positions, 1);
  r.render(scene, cam, 64, 64);  // nothing changed
  EXPECT_EQ(r.renderer().uploads().topology, 1);
  EXPECT_EQ(r.renderer().uploads().positions, 1);
  scene.skin.positions = bent_finger(60).positions;  // deformed: same topology
  scene.skin.positions_version = 2;
  const Image bent = r.render(scene, cam, 64, 64);
  EXPECT_EQ(r.renderer().uploads().topology, 1);
  EXPECT_EQ(r.renderer().uploads().positions, 2);
  EXPECT_NE(first.rgba, bent.rgba);
  scene.skin.positions_version = 0;  // unknown: always upload
  r.render(scene, cam, 64, 64);
  r.render(scene, cam, 64, 64);
  EXPECT_EQ(r.renderer().uploads().positions, 4);
  scene.skin = skin_of(make_uv_sphere(2, 8, 16));  // a new mesh, same versions: sizes differ
  r.render(scene, cam, 64, 64);
  EXPECT_EQ(r.renderer().uploads().topology, 2);
}

TEST(Renderer, RedrawsOnlyWhenTheFrameWouldChange) {
  OffscreenRenderer r;
  Scene scene = finger_scene(10);
  scene.skin.topology_version = 1;
  scene.skin.positions_version = 1;
  view::Camera cam = view::frame_box(view::bounds_of(bent_finger(10).positions), view::NamedView::back, 1.0);
  Renderer& renderer = r.renderer();
  EXPECT_TRUE(renderer.draw_if_changed(scene, cam, 64, 64));
  const Image first = renderer.capture();
  EXPECT_FALSE(renderer.draw_if_changed(scene, cam, 64, 64));  // nothing changed
  EXPECT_EQ(renderer.capture().rgba, first.rgba);
  EXPECT_EQ(renderer.frames_drawn(), 1);
  scene.spheres[0].center.x += 0.1;  // an overlay moved
  EXPECT_TRUE(renderer.draw_if_changed(scene, cam, 64, 64));
  cam.orbit(5, 0);
  EXPECT_TRUE(renderer.draw_if_changed(scene, cam, 64, 64));
  EXPECT_TRUE(renderer.draw_if_changed(scene, cam, 64, 48));  // resized
  scene.display.wireframe = true;
  EXPECT_TRUE(renderer.draw_if_changed(scene, cam, 64, 48));
  scene.skin.positions_version = 2;
  EXPECT_TRUE(renderer.draw_if_changed(scene, cam, 64, 48));
  EXPECT_FALSE(renderer.draw_if_changed(scene, cam, 64, 48));
  scene.skin.positions_version = 0;  // unknown: always drawn
  EXPECT_TRUE(renderer.draw_if_changed(scene, cam, 64, 48));
  EXPECT_TRUE(renderer.draw_if_changed(scene, cam, 64, 48));
  renderer.draw(scene, cam, 64, 48);  // draw() always draws
  EXPECT_EQ(renderer.frames_drawn(), 9);
}

TEST(Renderer, CapturesOpaqueRgbaOfTheRequestedSizeWithMultisampling) {
  OffscreenRenderer r;
  EXPECT_GE(r.renderer().samples(), 4);
  Scene scene;
  scene.spheres.push_back({{0, 0, 0}, 3, SphereKind::constraint});
  view::Camera cam;
  cam.distance = 20;
  const Image image = r.render(scene, cam, 97, 61);
  ASSERT_EQ(image.width, 97);
  ASSERT_EQ(image.height, 61);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i], 255);
  // Anti-aliased silhouette: along the middle row, the step from background to sphere passes
  // through intermediate colours.
  const auto bg = image.at(0, 30);
  int intermediate = 0;
  for (int x = 0; x < 97; ++x) {
    const auto p = image.at(x, 30);
    const int d = std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]);
    const auto c = image.at(48, 30);
    const int e = std::abs(p[0] - c[0]) + std::abs(p[1] - c[1]) + std::abs(p[2] - c[2]);
    if (d > 20 && e > 60 && x > 5 && x < 91) ++intermediate;
  }
  EXPECT_GE(intermediate, 2);
  EXPECT_THROW(r.render(scene, cam, 0, 10), GlError);
}

class ShaderErrors : public handrig::testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    for (const auto& e : fs::directory_iterator(std::string(HANDRIG_SOURCE_DIR) + "/shaders"))
      fs::copy_file(e.path(), dir_ / e.path().filename());
    setenv("HANDRIG_SHADER_DIR", dir_.c_str(), 1);
  }
  void TearDown() override {
    unsetenv("HANDRIG_SHADER_DIR");
    TempDirTest::TearDown();
  }
  std::string renderer_error() {
    auto context = create_offscreen_context();
    try {
      Renderer renderer(*context);
    } catch (const GlError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(ShaderErrors, AShaderThatFailsToCompileNamesItsFileAndQuotesTheLog) {
  std::ofstream(path("skin.frag"), std::ios::app) << "\nvoid broken() { undeclared_thing = 1; }\n";
  const std::string message = renderer_error();
  EXPECT_NE(message.find("shader skin.frag (fragment) failed to compile"), std::string::npos) << message;
  EXPECT_NE(message.find("2 = skin.frag"), std::string::npos) << message;
  EXPECT_NE(message.find("undeclared_thing"), std::string::npos) << message;
}

TEST_F(ShaderErrors, TheShaderFolderIsUsedWhenSetAndAMissingFileIsNamed) {
  fs::remove(path("grid.vert"));
  const std::string message = renderer_error();
  EXPECT_NE(message.find("shader grid.vert not found in HANDRIG_SHADER_DIR"), std::string::npos) << message;
}

TEST(VertexNormals, AreAreaWeightedUnitAndOutward) {
  const Mesh sphere = make_uv_sphere(2, 16, 32);
  const auto normals = area_weighted_normals(sphere.positions, sphere.triangles);
  ASSERT_EQ(normals.size(), sphere.positions.size());
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const glm::dvec3 n{normals[i][0], normals[i][1], normals[i][2]};
    EXPECT_NEAR(glm::length(n), 1, 1e-6);
    EXPECT_GT(glm::dot(n, sphere.positions[i] * 0.5), 0.99) << "vertex " << i;
  }
  // Vertex 0 shared by a triangle facing +z (cross product 16) and one facing -x (1): weighted 16:1.
  const std::vector<glm::dvec3> p{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, -1}, {0, 1, 0}};
  const std::vector<std::array<int, 3>> t{{0, 1, 2}, {0, 4, 3}};
  const auto n = area_weighted_normals(p, t);
  EXPECT_NEAR(n[0][2], 16 / std::sqrt(16.0 * 16 + 1), 1e-6);
  EXPECT_NEAR(n[0][0], -1 / std::sqrt(16.0 * 16 + 1), 1e-6);
  const std::vector<glm::dvec3> lonely{{0, 0, 0}};
  EXPECT_EQ(area_weighted_normals(lonely, {})[0], (std::array<float, 3>{0, 0, 1}));
}

TEST(OverlayInstances, FlattenSpheresPolylinesAndTheSkeletonInTheirColours) {
  Scene scene;
  scene.spheres = {{{1, 2, 3}, 0.5, SphereKind::inflation, true}};
  Polyline line;
  line.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  line.closed = true;
  line.marked = {1, 7};  // 7 is out of range: skipped
  scene.polylines = {line};
  scene.skeleton.joints = {{0, 0, 0}, {0, 3, 0}};
  scene.skeleton.parents = {-1, 0};
  scene.skeleton.joint_radius = 0.4;
  scene.skeleton.selected = 1;
  const OverlayInstances o = overlay_instances(scene);
  // 1 sphere + 3 polyline corners + 1 marker + 2 joints; 3 closed-line segments + 1 bone.
  ASSERT_EQ(o.spheres.size(), 7u);
  ASSERT_EQ(o.tubes.size(), 4u);
  EXPECT_EQ(o.spheres[0].center_radius, (std::array<float, 4>{1, 2, 3, 0.5}));
  EXPECT_EQ(o.spheres[0].color_marks[3], 1.0f);
  EXPECT_FLOAT_EQ(o.spheres[0].color_marks[1], to_linear(palette::inflation_point)[1]);
  EXPECT_EQ(o.tubes[2].to_radius[0], 0.0f);  // closing segment back to the first point
  EXPECT_FLOAT_EQ(o.spheres[4].color_marks[0], to_linear(palette::marker)[0]);
  EXPECT_FLOAT_EQ(o.spheres[6].color_marks[0], to_linear(palette::joint)[0]);
  EXPECT_EQ(o.spheres[6].color_marks[3], 1.0f);  // the selected joint
  EXPECT_EQ(o.spheres[5].color_marks[3], 0.0f);
  EXPECT_FLOAT_EQ(o.tubes[3].from_radius[3], 0.55f * 0.4f);
  EXPECT_FLOAT_EQ(o.tubes[3].to_radius[3], 0.25f * 0.4f);
}

TEST(OverlayInstances, MarkFlaggedSpheresAndDrawTheCageInItsColour) {
  Scene scene;
  scene.spheres = {{{0, 0, 0}, 0.5, SphereKind::standard, false, true}, {{1, 0, 0}, 0.5, SphereKind::standard, true, true}};
  scene.cage.corners = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  scene.cage.edges = {{0, 1}, {0, 2}, {1, 5}};  // 5 is out of range: skipped
  scene.cage.radius = 0.1;
  const OverlayInstances o = overlay_instances(scene);
  ASSERT_EQ(o.spheres.size(), 5u);
  EXPECT_EQ(o.spheres[0].color_marks[3], 2.0f);  // flag
  EXPECT_EQ(o.spheres[1].color_marks[3], 3.0f);  // flag and highlight
  EXPECT_FLOAT_EQ(o.spheres[2].center_radius[3], 0.25f);
  EXPECT_FLOAT_EQ(o.spheres[4].color_marks[2], to_linear(palette::cage)[2]);
  ASSERT_EQ(o.tubes.size(), 2u);
  EXPECT_EQ(o.tubes[1].to_radius, (std::array<float, 4>{0, 2, 0, 0.1f}));
}

TEST(ClosedSurface, OnlyAClosedOutwardMeshMayHaveItsBackFacesCulled) {
  const Mesh sphere = make_uv_sphere(1.0, 8, 16);
  EXPECT_TRUE(is_closed_outward(sphere.positions, sphere.triangles));
  std::vector<std::array<int, 3>> inward = sphere.triangles;
  for (auto& t : inward) std::swap(t[1], t[2]);
  EXPECT_FALSE(is_closed_outward(sphere.positions, inward));
  const std::vector<std::array<int, 3>> open(sphere.triangles.begin() + 1, sphere.triangles.end());
  EXPECT_FALSE(is_closed_outward(sphere.positions, open));
  EXPECT_FALSE(is_closed_outward(sphere.positions, {}));
  const Mesh finger = bent_finger(30);
  EXPECT_TRUE(is_closed_outward(finger.positions, finger.triangles));
}

class PngFiles : public handrig::testing::TempDirTest {};

TEST_F(PngFiles, RoundTripAndErrorsNameThePath) {
  Image image(3, 2);
  image.set(2, 1, {10, 20, 30, 255});
  image.set(0, 0, {255, 0, 0, 128});
  write_png(image, path("a.png"));
  const Image back = read_png(path("a.png"));
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.rgba, image.rgba);
  try {
    read_png(path("missing.png"));
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos);
  }
  EXPECT_THROW(write_png(image, path("no/such/folder/a.png")), InputError);
}

TEST(ImageCompare, CountsPixelsOffByMoreThanTheTolerance) {
  Image a(10, 10), b(10, 10);
  b.set(3, 3, {11, 0, 0, 0});  // off by 11: counts
  b.set(4, 4, {10, 0, 0, 0});  // off by 10: within
  const Comparison c = compare(a, b);
  EXPECT_EQ(c.differing, 1u);
  EXPECT_EQ(c.max_channel_error, 11);
  EXPECT_DOUBLE_EQ(c.fraction, 0.01);
  EXPECT_FALSE(c.matches({}));
  EXPECT_TRUE(c.matches({10, 0.01}));
  EXPECT_EQ(c.diff.at(3, 3), (std::array<std::uint8_t, 4>{255, 0, 255, 255}));
  EXPECT_FALSE(compare(a, Image(10, 9)).same_size);
}

}  // namespace
}  // namespace handrig::render::testing
