// The base-colour texture through the command line: the family hand as skinned glTF with a red and
// blue checker embedded, rigged by `autorig`, rendered with `--show texture`: the skin shows both
// colours (and without `texture`, neither); a rig whose mesh has no texture is refused naming the
// mesh file. HANDRIG_KEEP_SHOTS=DIR keeps the pictures there for a human to look at.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "cli/png_file.h"
#include "cli/run_handrig.h"
#include "support/hand_family.h"

namespace handrig::cli_test {
namespace {

using ::testing::HasSubstr;

const testing::FamilyHand& family_hand() { return testing::metre_hand_down_y(HANDRIG_SOURCE_DIR); }

/// Pixels of `png` that read as the checker's red, and as its blue (shaded: hue, not brightness).
std::pair<int, int> red_and_blue(const Png& png) {
  int red = 0, blue = 0;
  for (std::size_t i = 0; i + 3 < png.rgba.size(); i += 4) {
    const int r = png.rgba[i], g = png.rgba[i + 1], b = png.rgba[i + 2];
    red += r > 90 && r > 3 * b && r > 3 * g;  // the skin's own colour, shaded, keeps g > r / 2
    blue += b > 90 && b > 2 * r && b > 2 * g;
  }
  return {red, blue};
}

void keep(const std::string& file) {
  if (const char* dir = std::getenv("HANDRIG_KEEP_SHOTS"))
    std::filesystem::copy_file(file, std::filesystem::path(dir) / std::filesystem::path(file).filename(),
                               std::filesystem::copy_options::overwrite_existing);
}

TEST(CliTexture, TheCheckerShowsOnTheSkinWithShowTexture) {
  const TempDir dir("texture");
  testing::write_skinned_gltf(dir / "hand.glb", family_hand(), testing::webxr_name);
  testing::add_checker_texture(dir / "hand.glb", 256, 8, {220, 30, 30}, {30, 60, 220});
  const RunResult rig = run_handrig({"autorig", dir / "hand.glb", "--out", dir / "hand.rig.json"});
  ASSERT_EQ(rig.status, 0) << rig.err;
  EXPECT_THAT(rig.out, HasSubstr("base-colour texture 256x256"));
  for (const char* view : {"back", "palm"}) {
    const std::string shot = dir / (std::string("textured_") + view + ".png");
    const RunResult run = run_handrig({"render", dir / "hand.rig.json", "--view", view, "--size", "400x400", "--show", "skin,texture", "--out", shot});
    ASSERT_EQ(run.status, 0) << run.err;
    keep(shot);
    const auto [red, blue] = red_and_blue(read_png(shot));
    EXPECT_GT(red, 2000) << view;
    EXPECT_GT(blue, 2000) << view;
  }
  const std::string plain = dir / "plain.png";
  ASSERT_EQ(run_handrig({"render", dir / "hand.rig.json", "--view", "back", "--size", "400x400", "--out", plain}).status, 0);
  keep(plain);
  const auto [red, blue] = red_and_blue(read_png(plain));
  EXPECT_LT(red + blue, 20);
}

TEST(CliTexture, ARigWhoseMeshHasNoTextureIsRefusedNamingTheMesh) {
  const RunResult run = run_handrig({"render", source_path("assets/hand.rig.json"), "--show", "texture", "--out", "/tmp/never.png"});
  EXPECT_NE(run.status, 0);
  EXPECT_THAT(run.err, HasSubstr("hand.obj: --show texture: the mesh has no base-colour texture with uvs"));
}

}  // namespace
}  // namespace handrig::cli_test
