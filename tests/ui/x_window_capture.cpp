#include "x_window_capture.h"

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <array>
#include <bit>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace handrig::ui_test {
namespace {

/// The byte of `pixel` under `mask` (a channel of a TrueColor visual).
std::uint8_t channel(unsigned long pixel, unsigned long mask) {
  if (mask == 0) return 0;
  const int shift = std::countr_zero(mask);
  const unsigned long bits = (pixel & mask) >> shift, top = mask >> shift;
  return static_cast<std::uint8_t>(bits * 255 / top);
}

}  // namespace

std::string window_named(const std::string& pattern) {
  const std::string command = "xdotool search --name '" + pattern + "' 2>/dev/null | head -n 1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::array<char, 64> buffer{};
  std::string id;
  while (fgets(buffer.data(), buffer.size(), pipe.get())) id += buffer.data();
  while (!id.empty() && (id.back() == '\n' || id.back() == '\r')) id.pop_back();
  if (id.empty()) throw std::runtime_error("no window named like '" + pattern + "'");
  return id;
}

render::Image capture_window(const std::string& id) {
  std::unique_ptr<Display, int (*)(Display*)> display(XOpenDisplay(nullptr), XCloseDisplay);
  if (!display) throw std::runtime_error("cannot open the X display");
  const Window window = std::stoul(id);
  XWindowAttributes attributes;
  if (!XGetWindowAttributes(display.get(), window, &attributes)) throw std::runtime_error("no X window " + id);
  const auto destroy = [](XImage* image) { XDestroyImage(image); };  // a macro in Xutil.h
  std::unique_ptr<XImage, decltype(destroy)> image(
      XGetImage(display.get(), window, 0, 0, attributes.width, attributes.height, AllPlanes, ZPixmap), destroy);
  if (!image) throw std::runtime_error("cannot read the pixels of X window " + id);
  render::Image out(attributes.width, attributes.height);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const unsigned long p = XGetPixel(image.get(), x, y);
      out.set(x, y, {channel(p, image->red_mask), channel(p, image->green_mask), channel(p, image->blue_mask), 255});
    }
  return out;
}

}  // namespace handrig::ui_test
