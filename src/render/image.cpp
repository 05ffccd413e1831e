// PNG files through stb (Debian's libstb: stb_image and stb_image_write compiled into libstb).
#include "render/image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <cerrno>
#include <cstring>

#include "dffd/error.h"

namespace handrig::render {

void write_png(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 || image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw InputError("cannot write PNG '" + path + "': the image is empty or its size does not match its pixels");
  errno = 0;
  if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw InputError("cannot write PNG '" + path + "': " + (errno ? std::strerror(errno) : "write failed") +
                     " (does the folder exist and is it writable?)");
}

Image read_png(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) throw InputError("cannot read PNG '" + path + "': " + stbi_failure_reason());
  Image image(w, h);
  std::memcpy(image.rgba.data(), data, image.rgba.size());
  stbi_image_free(data);
  return image;
}

}  // namespace handrig::render
