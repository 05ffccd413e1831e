#pragma once
// Comparing a rendered image with a golden one, and the files a failure leaves behind.
#include <string>

#include "render/image.h"

namespace handrig::render::testing {

/// The golden tolerance: a pixel differs when one of its channels is off by more than
/// `channel_tolerance` (of 255); images match when at most `max_fraction` of pixels differ.
struct Tolerance {
  int channel_tolerance = 10;
  double max_fraction = 0.005;
};

struct Comparison {
  bool same_size = false;
  std::size_t differing = 0;  ///< pixels off by more than the channel tolerance
  double fraction = 1;        ///< differing / all pixels
  int max_channel_error = 0;  ///< largest channel difference anywhere, 0..255
  Image diff;                 ///< the expected image dimmed, differing pixels in magenta
  bool matches(const Tolerance& t) const { return same_size && fraction <= t.max_fraction; }
  std::string summary() const;  ///< "123 of 172800 pixels (0.07%) differ, max channel error 31"
};

Comparison compare(const Image& actual, const Image& expected, const Tolerance& tolerance = {});

}  // namespace handrig::render::testing
