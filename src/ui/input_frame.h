#pragma once
// One frame's worth of window input as plain data, in the order it happened: what the input
// mapping (hotkeys.h, viewport_controller.h) consumes. Positions are framebuffer pixels, x right
// and y down from the top-left corner, as view::Pixel; keys are GLFW key codes.
#include <vector>

#include "view/projection.h"

namespace handrig::ui {

struct Modifiers {
  bool shift = false;
  bool ctrl = false;
  bool alt = false;
  friend bool operator==(const Modifiers&, const Modifiers&) = default;
};

enum class MouseButton { left, right, middle };

struct InputEvent {
  enum class Type { key, press, release, move, scroll };
  Type type = Type::move;
  int key = 0;                            ///< Type::key: the GLFW key code pressed (or repeated)
  MouseButton button = MouseButton::left;  ///< press, release
  view::Pixel position;                    ///< the cursor when it happened
  double scroll = 0;                       ///< Type::scroll: wheel steps, > 0 away from the user
  Modifiers modifiers;
};

struct InputFrame {
  std::vector<InputEvent> events;
  view::Pixel cursor;  ///< where the cursor is now
  Modifiers modifiers;  ///< held now
};

}  // namespace handrig::ui
