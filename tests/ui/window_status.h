#pragma once
// The editor's status line as the window shows it, read from the X server's pixels with no event
// sent to the editor (an F12 screenshot would overwrite the line with "screenshot: wrote ...").
#include <chrono>
#include <string>

#include "render/image.h"
#include "screen_text.h"

namespace handrig::ui_test {

/// What the editor's window (the window named "handrig ...") shows now.
render::Image shown_window();

/// The status line of a `width` x `height` editor window showing `image`.
std::string status_line(const ScreenText& text, const render::Image& image, int width, int height);

/// Reads the window's status line until it holds `part` or `timeout` passes; returns the last line
/// read. With HANDRIG_UI_SHOTS set the last capture is kept there as `keep_as`.png (written
/// beside `folder` first).
std::string status_once_it_holds(const ScreenText& text, int width, int height, const std::string& part, const std::string& folder,
                                 const std::string& keep_as, std::chrono::milliseconds timeout = std::chrono::seconds(20));

}  // namespace handrig::ui_test
