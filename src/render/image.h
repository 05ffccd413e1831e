#pragma once
// An RGBA8 image, row 0 at the top (as pixel coordinates in view/projection.h), and its PNG files.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace handrig::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes, row-major from the top row

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}

  /// The 4 bytes of pixel (column x, row y).
  std::array<std::uint8_t, 4> at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
  void set(int x, int y, std::array<std::uint8_t, 4> c) {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    for (int k = 0; k < 4; ++k) rgba[i + k] = c[k];
  }
};

/// Writes `image` as an RGBA PNG; throws InputError naming `path` when it cannot.
void write_png(const Image& image, const std::string& path);
/// Reads a PNG (any channel count, converted to RGBA8); throws InputError naming `path` and the
/// decoder's reason when it cannot.
Image read_png(const std::string& path);

}  // namespace handrig::render
