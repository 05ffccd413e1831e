#pragma once
// The keyboard mapped to workspace actions: one table (the Help window lists it too), and the
// keys of the open dialog. Keys are GLFW key codes; modifiers must match exactly.
#include <span>
#include <string>

#include "ui/input_frame.h"
#include "ui/workspace.h"

namespace handrig::ui {

struct Hotkey {
  int key;
  Modifiers modifiers;
  const char* keys;  ///< as the Help window shows it, e.g. "Ctrl+Shift+Z"
  const char* what;  ///< e.g. "redo"
  void (*run)(Workspace& workspace);
};

/// Every hotkey of the editor, in the order Help lists them.
std::span<const Hotkey> hotkeys();

/// Applies the frame's key presses: the open dialog's keys when a modal is open, else the
/// hotkeys (not while a text field has the keyboard: `typing`). F12 (screenshot) always works.
/// Errors propagate; the keys after a failing one are dropped.
void apply_keys(const InputFrame& frame, bool typing, Workspace& workspace);

}  // namespace handrig::ui
