// The base-colour texture on the skin, checked without goldens: a square facing the camera with a
// two-colour texture (red in the top-left and bottom-right quarters, blue in the other two) shows
// each colour in its own quarters, the right way up (uv v = 1 at the texture's top row), and only
// when Display::texture is on; its uvs come through vertex_uvs from a mesh's per-corner uvs.
#include <gtest/gtest.h>

#include <memory>

#include "render/skin_uvs.h"
#include "render_support.h"
#include "test_scenes.h"

namespace handrig::render::testing {
namespace {

class Texture : public RenderSuite<Texture> {
 protected:
  Texture() { vp = {300, 300}; }
};

/// A square of side 4 cm in the z = 0 plane facing +z (the default camera's eye), uvs (0, 0) at its
/// bottom-left corner and (1, 1) at its top-right, given per corner as a mesh file carries them.
Mesh textured_square() {
  Mesh m;
  m.positions = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.uv_triangles = m.triangles;
  return m;
}

/// 64 x 64 pixels, row 0 at the top: red where (column < 32) == (row < 32), blue elsewhere.
std::shared_ptr<const Image> two_colour_texture() {
  auto image = std::make_shared<Image>(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      image->set(x, y, (x < 32) == (y < 32) ? std::array<std::uint8_t, 4>{230, 20, 20, 255} : std::array<std::uint8_t, 4>{20, 20, 230, 255});
  return image;
}

view::Camera facing_camera() {
  view::Camera cam;
  cam.target = {0, 0, 0};
  cam.distance = 12;
  return cam;
}

bool reddish(const Rgb& c) { return c.r > 2 * c.b && c.r > 0.3; }
bool bluish(const Rgb& c) { return c.b > 2 * c.r && c.b > 0.3; }

TEST(SkinUvs, EachVertexTakesItsCornersUv) {
  const Mesh m = textured_square();
  const std::vector<std::array<float, 2>> uvs = vertex_uvs(m);
  ASSERT_EQ(uvs.size(), 4u);
  EXPECT_EQ(uvs[2], (std::array<float, 2>{1, 1}));
  EXPECT_EQ(uvs[3], (std::array<float, 2>{0, 1}));
  Mesh bad = m;
  bad.uv_triangles[1][2] = 7;  // past the uvs
  EXPECT_TRUE(vertex_uvs(bad).empty());
  bad.uv_triangles.pop_back();  // one face without uvs
  EXPECT_TRUE(vertex_uvs(bad).empty());
}

TEST_F(Texture, EachQuarterShowsItsTexturesColourTheRightWayUp) {
  const Mesh square = textured_square();
  Scene scene;
  scene.display.grid = false;
  scene.display.texture = true;
  scene.skin = skin_of(square);
  scene.skin.uvs = vertex_uvs(square);
  scene.skin.texture = two_colour_texture();
  const view::Camera cam = facing_camera();
  const Image image = render(scene, cam, "texture_quarters");
  struct Probe {
    glm::dvec3 at;
    bool red;
  };
  // Top-left and bottom-right red, the others blue (world +y is the image's up).
  for (const Probe& p : {Probe{{-1, 1, 0}, true}, Probe{{1, -1, 0}, true}, Probe{{1, 1, 0}, false}, Probe{{-1, -1, 0}, false}}) {
    const auto s = view::project(cam, vp, p.at);
    ASSERT_TRUE(s);
    const Rgb c = color_at(image, static_cast<int>(s->pixel.x), static_cast<int>(s->pixel.y));
    EXPECT_TRUE(p.red ? reddish(c) : bluish(c)) << "at (" << p.at.x << ", " << p.at.y << "): rgb " << c.r << " " << c.g << " " << c.b
                                                 << ", expected " << (p.red ? "red" : "blue");
  }

  // Display::texture off: the skin's own material, the same colour in every quarter.
  scene.display.texture = false;
  const Image plain = render(scene, cam, "texture_off");
  const auto a = view::project(cam, vp, {-1, 1, 0}), b = view::project(cam, vp, {1, 1, 0});
  const Rgb ca = color_at(plain, static_cast<int>(a->pixel.x), static_cast<int>(a->pixel.y));
  const Rgb cb = color_at(plain, static_cast<int>(b->pixel.x), static_cast<int>(b->pixel.y));
  EXPECT_FALSE(reddish(ca) || bluish(ca));
  EXPECT_LT(color_distance(ca, cb), 0.05);
}

TEST_F(Texture, ASkinWithoutUvsIsDrawnInItsMaterialEvenWithTheTextureOn) {
  const Mesh square = textured_square();
  Scene scene;
  scene.display.grid = false;
  scene.display.texture = true;
  scene.skin = skin_of(square);
  scene.skin.texture = two_colour_texture();
  const view::Camera cam = facing_camera();
  const Image image = render(scene, cam, "texture_without_uvs");
  const auto s = view::project(cam, vp, {-1, 1, 0});
  const Rgb c = color_at(image, static_cast<int>(s->pixel.x), static_cast<int>(s->pixel.y));
  EXPECT_FALSE(reddish(c) || bluish(c)) << "rgb " << c.r << " " << c.g << " " << c.b;
}

}  // namespace
}  // namespace handrig::render::testing
