#include "png_file.h"

#include <memory>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace handrig::cli_test {

Png read_png(const std::string& path) {
  Png png;
  int channels = 0;
  std::unique_ptr<unsigned char, void (*)(void*)> data(stbi_load(path.c_str(), &png.width, &png.height, &channels, 4),
                                                       stbi_image_free);
  if (data) png.rgba.assign(data.get(), data.get() + std::size_t(png.width) * png.height * 4);
  return png;
}

}  // namespace handrig::cli_test
