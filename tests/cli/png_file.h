#pragma once
// A PNG the command line wrote, read back for the CLI tests (stb_image, compiled once in png_file.cpp).
#include <string>
#include <vector>

namespace handrig::cli_test {

/// A PNG read back as RGBA8: width * height * 4 bytes, rows top to bottom (empty when it cannot be read).
struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
};

Png read_png(const std::string& path);

}  // namespace handrig::cli_test
