#include "render_support.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace handrig::render::testing {

std::string golden_path(const std::string& name) {
  return std::string(HANDRIG_SOURCE_DIR) + "/tests/render/golden/" + name + ".png";
}

std::string failure_dir() { return HANDRIG_RENDER_FAILURE_DIR; }

::testing::AssertionResult matches_golden(const Image& image, const std::string& name, const Tolerance& tolerance) {
  dump(image, name);
  const std::string golden = golden_path(name);
  if (const char* bless = std::getenv("HANDRIG_BLESS"); bless && std::string(bless) == "1") {
    write_png(image, golden);
    return ::testing::AssertionSuccess() << "blessed " << golden;
  }
  if (!std::filesystem::exists(golden))
    return ::testing::AssertionFailure() << "no golden image " << golden
                                         << ": look at the rendering, then run with HANDRIG_BLESS=1 to create it";
  const Comparison c = compare(image, read_png(golden), tolerance);
  if (c.matches(tolerance)) return ::testing::AssertionSuccess() << c.summary();
  std::filesystem::create_directories(failure_dir());
  const std::string actual = failure_dir() + "/" + name + ".actual.png", diff = failure_dir() + "/" + name + ".diff.png";
  write_png(image, actual);
  if (c.same_size) write_png(c.diff, diff);
  return ::testing::AssertionFailure() << name << " does not match " << golden << ": " << c.summary() << " (allowed "
                                       << 100 * tolerance.max_fraction << "% off by more than "
                                       << tolerance.channel_tolerance << "/255)\n  actual: " << actual
                                       << "\n  diff:   " << (c.same_size ? diff : "(sizes differ)")
                                       << "\n  if the change is intended, look at it and re-bless with HANDRIG_BLESS=1";
}

void dump(const Image& image, const std::string& name) {
  const char* dir = std::getenv("HANDRIG_RENDER_DUMP_DIR");
  if (!dir || !*dir) return;
  std::filesystem::create_directories(dir);
  write_png(image, std::string(dir) + "/" + name + ".png");
}

Rgb color_at(const Image& image, int x, int y) {
  const auto p = image.at(x, y);
  return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f};
}

double color_distance(const Rgb& a, const Rgb& b) {
  return std::sqrt((a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g) + (a.b - b.b) * (a.b - b.b));
}

double chroma_distance(const Rgb& a, const Rgb& b) {
  const double sa = std::max(a.r + a.g + a.b, 1e-3f), sb = std::max(b.r + b.g + b.b, 1e-3f);
  return color_distance({float(a.r / sa), float(a.g / sa), float(a.b / sa)},
                        {float(b.r / sb), float(b.g / sb), float(b.b / sb)});
}

/// Hue made continuous along the ramp: yellow 60 > orange > red > magenta > purple > indigo.
double ramp_hue(const Rgb& c) {
  const double mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
  if (mx <= 0 || (mx - mn) / mx < 0.25) return NAN;
  double h;
  if (mx == c.r) h = 60 * std::fmod((c.g - c.b) / (mx - mn), 6.0);
  else if (mx == c.g) h = 60 * ((c.b - c.r) / (mx - mn) + 2);
  else h = 60 * ((c.r - c.g) / (mx - mn) + 4);
  if (h > 180) h -= 360;
  return h;
}

}  // namespace handrig::render::testing
