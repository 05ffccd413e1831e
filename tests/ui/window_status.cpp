#include "window_status.h"

#include <filesystem>

#include "editor_process.h"
#include "window_test.h"
#include "x_window_capture.h"

namespace handrig::ui_test {

render::Image shown_window() { return capture_window(window_named("^handrig")); }

std::string status_line(const ScreenText& text, const render::Image& image, int width, int height) {
  return text.read_line(image, status_bar_region(width, height));
}

std::string status_once_it_holds(const ScreenText& text, int width, int height, const std::string& part, const std::string& folder,
                                 const std::string& keep_as, std::chrono::milliseconds timeout) {
  render::Image image;
  std::string status;
  wait_until(
      [&] {
        image = shown_window();
        status = status_line(text, image, width, height);
        return status.find(part) != std::string::npos;
      },
      timeout);
  const std::string file = (std::filesystem::path(folder) / (keep_as + ".png")).string();
  render::write_png(image, file);
  keep_shot(file, keep_as);
  return status;
}

}  // namespace handrig::ui_test
