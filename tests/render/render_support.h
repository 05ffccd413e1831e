#pragma once
// What the render tests share: the backend they run on, golden files and what a failure leaves
// behind, image probes (colour at a pixel, centroid of a colour), and optional dumps of every
// rendered image for a human to look at.
//
// Environment:
//   HANDRIG_GL_BACKEND=egl|osmesa  the backend (ctest runs every test once with each)
//   HANDRIG_BLESS=1                write the goldens from what is rendered instead of comparing
//   HANDRIG_RENDER_DUMP_DIR=DIR    also write every image a test renders to DIR/NAME.png
#include <memory>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "image_compare.h"
#include "render/image.h"
#include "render/offscreen.h"
#include "render/palette.h"
#include "view/projection.h"

namespace handrig::render::testing {

/// tests/render/golden/NAME.png in the source tree.
std::string golden_path(const std::string& name);
/// The folder where failures leave NAME.actual.png and NAME.diff.png (in the build tree).
std::string failure_dir();

/// Compares `image` with golden NAME (or blesses it when HANDRIG_BLESS=1). On a mismatch it writes
/// the actual and diff images to failure_dir() and the failure message gives their paths.
::testing::AssertionResult matches_golden(const Image& image, const std::string& name, const Tolerance& tolerance = {});

/// Writes `image` to $HANDRIG_RENDER_DUMP_DIR/NAME.png when that variable is set.
void dump(const Image& image, const std::string& name);

/// The colour of a pixel as an sRGB triple in [0, 1].
Rgb color_at(const Image& image, int x, int y);
/// Euclidean distance between two colours, in [0, sqrt(3)].
double color_distance(const Rgb& a, const Rgb& b);
/// Hue-ish distance: between the colours' chromaticities (each divided by its r + g + b), so
/// shading (brightness) matters less than which colour it is.
double chroma_distance(const Rgb& a, const Rgb& b);

/// Hue in degrees along the heat ramp, continuous from cold indigo (about -125) through magenta
/// and orange to hot yellow (60); NaN for greys (saturation < 0.25), such as the neutral skin
/// outside a region of influence.
double ramp_hue(const Rgb& c);

/// A test fixture with one offscreen context for its whole suite (`Suite` is the fixture itself,
/// so each suite gets its own) and a viewport the fixture sets.
template <class Suite>
class RenderSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer_ = std::make_unique<OffscreenRenderer>(); }
  static void TearDownTestSuite() { renderer_.reset(); }
  /// Renders at the viewport's size and dumps the image under `dump_name` (see dump()).
  Image render(const Scene& scene, const view::Camera& camera, const std::string& dump_name) {
    Image image = renderer_->render(scene, camera, vp.width, vp.height);
    dump(image, dump_name);
    return image;
  }

  static inline std::unique_ptr<OffscreenRenderer> renderer_;
  view::Viewport vp{400, 300};
};

/// Centroid and count of the pixels for which `select(colour)` holds.
struct Blob {
  view::Pixel centroid;
  std::size_t count = 0;
};
template <typename Select>
Blob find_blob(const Image& image, Select select) {
  Blob b;
  double sx = 0, sy = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (select(color_at(image, x, y))) {
        sx += x + 0.5;
        sy += y + 0.5;
        ++b.count;
      }
  if (b.count) b.centroid = {sx / b.count, sy / b.count};
  return b;
}

}  // namespace handrig::render::testing
