#pragma once
// A window's pixels as the X server holds them now (XGetImage on the display the tests run in),
// read without sending the window any event: what a user sees when nothing moves. The editor's
// F12 screenshot needs a key press, which itself makes the editor draw; this does not.
#include <string>

#include "render/image.h"

namespace handrig::ui_test {

/// The id of the first window whose name matches the regular expression `pattern` (xdotool
/// search --name); throws std::runtime_error when there is none.
std::string window_named(const std::string& pattern);

/// The window `id`'s pixels (RGBA, alpha 255); throws std::runtime_error when the display or the
/// window cannot be read.
render::Image capture_window(const std::string& id);

}  // namespace handrig::ui_test
