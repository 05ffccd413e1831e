#include "image_compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace handrig::render::testing {

std::string Comparison::summary() const {
  if (!same_size) return "the images differ in size";
  char text[160];
  std::snprintf(text, sizeof text, "%zu pixels (%.3f%%) differ, max channel error %d", differing, 100 * fraction,
                max_channel_error);
  return text;
}

Comparison compare(const Image& actual, const Image& expected, const Tolerance& tolerance) {
  Comparison c;
  c.same_size = actual.width == expected.width && actual.height == expected.height && actual.width > 0;
  if (!c.same_size) return c;
  c.diff = Image(expected.width, expected.height);
  for (int y = 0; y < expected.height; ++y)
    for (int x = 0; x < expected.width; ++x) {
      const auto a = actual.at(x, y), e = expected.at(x, y);
      int worst = 0;
      for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(int(a[k]) - int(e[k])));
      c.max_channel_error = std::max(c.max_channel_error, worst);
      if (worst > tolerance.channel_tolerance) {
        ++c.differing;
        c.diff.set(x, y, {255, 0, 255, 255});
      } else {
        c.diff.set(x, y, {std::uint8_t(e[0] / 3), std::uint8_t(e[1] / 3), std::uint8_t(e[2] / 3), 255});
      }
    }
  c.fraction = static_cast<double>(c.differing) / (static_cast<double>(expected.width) * expected.height);
  return c;
}

}  // namespace handrig::render::testing
