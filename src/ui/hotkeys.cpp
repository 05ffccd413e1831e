#include "ui/hotkeys.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "editor/point_commands.h"

namespace handrig::ui {
namespace {

constexpr Modifiers kNone{};
constexpr Modifiers kCtrl{.ctrl = true};
constexpr Modifiers kCtrlShift{.shift = true, .ctrl = true};
constexpr Modifiers kShift{.shift = true};

void delete_selection(Workspace& w) {
  const std::vector<int> ids = w.state().selection.points;
  if (ids.empty()) return w.note("nothing to delete: select control points first");
  w.edit(editor::delete_points(ids), EditKind::rest);
}

void use_tool(Workspace& w, editor::Tool tool, const char* name) {
  w.editor().set_tool(tool);
  w.note(std::string(name) + " tool");
}

void wrinkle_step(Workspace& w, editor::WrinkleStep step) {
  w.editor().set_wrinkle_step(step);
  w.editor().set_tool(editor::Tool::wrinkle);
  w.note(std::string("Wrinkle tool: clicks edit the ") + to_string(step) + " of the selected wrinkle");
}

constexpr Hotkey kHotkeys[] = {
    {GLFW_KEY_Z, kCtrl, "Ctrl+Z", "undo", [](Workspace& w) { w.undo(); }},
    {GLFW_KEY_Z, kCtrlShift, "Ctrl+Shift+Z", "redo", [](Workspace& w) { w.redo(); }},
    {GLFW_KEY_Y, kCtrl, "Ctrl+Y", "redo", [](Workspace& w) { w.redo(); }},
    {GLFW_KEY_S, kCtrl, "Ctrl+S", "save", [](Workspace& w) { w.save(); }},
    {GLFW_KEY_S, kCtrlShift, "Ctrl+Shift+S", "save as", [](Workspace& w) { w.show_file_dialog(FilePurpose::save_rig_as); }},
    {GLFW_KEY_O, kCtrl, "Ctrl+O", "open a rig", [](Workspace& w) { w.show_file_dialog(FilePurpose::open_rig); }},
    {GLFW_KEY_I, kCtrl, "Ctrl+I", "import a mesh into a new rig", [](Workspace& w) { w.show_file_dialog(FilePurpose::import_mesh); }},
    {GLFW_KEY_Q, kCtrl, "Ctrl+Q", "quit", [](Workspace& w) { w.request_quit(); }},
    {GLFW_KEY_F1, kNone, "F1", "these keys", [](Workspace& w) { w.dialogs.help = true; }},
    {GLFW_KEY_F12, kNone, "F12", "screenshot beside the rig", [](Workspace& w) { w.request_screenshot(w.next_screenshot_path()); }},
    {GLFW_KEY_Q, kNone, "Q", "Select tool", [](Workspace& w) { use_tool(w, editor::Tool::select, "Select"); }},
    {GLFW_KEY_P, kNone, "P", "Place tool (Shift: constraint, Ctrl: inflation)",
     [](Workspace& w) { use_tool(w, editor::Tool::spawn_standard, "Place"); }},
    {GLFW_KEY_G, kNone, "G", "Move tool", [](Workspace& w) { use_tool(w, editor::Tool::move_points, "Move"); }},
    {GLFW_KEY_R, kNone, "R", "Pose tool (Shift: second DOF)", [](Workspace& w) { use_tool(w, editor::Tool::pose_joint, "Pose"); }},
    {GLFW_KEY_J, kNone, "J", "Move joint tool", [](Workspace& w) { use_tool(w, editor::Tool::move_joint, "Move joint"); }},
    {GLFW_KEY_K, kNone, "K", "Wrinkle tool (Ctrl+click a wrinkle's point to edit that wrinkle)",
     [](Workspace& w) { use_tool(w, editor::Tool::wrinkle, "Wrinkle"); }},
    {GLFW_KEY_L, kNone, "L", "Wrinkle tool: clicks put points in or out of the line", [](Workspace& w) { wrinkle_step(w, editor::WrinkleStep::line); }},
    {GLFW_KEY_I, kNone, "I", "Wrinkle tool: clicks put points in or out of the influenced set",
     [](Workspace& w) { wrinkle_step(w, editor::WrinkleStep::influenced); }},
    {GLFW_KEY_A, kNone, "A", "Wrinkle tool: two clicks set the axis points", [](Workspace& w) { wrinkle_step(w, editor::WrinkleStep::axis); }},
    {GLFW_KEY_N, kNone, "N", "Wrinkle tool: a click sets the inflation point", [](Workspace& w) { wrinkle_step(w, editor::WrinkleStep::inflation); }},
    {GLFW_KEY_DELETE, kNone, "Delete", "delete the selected points", delete_selection},
    {GLFW_KEY_BACKSPACE, kNone, "Backspace", "delete the selected points", delete_selection},
    {GLFW_KEY_ESCAPE, kNone, "Esc", "clear the selection", [](Workspace& w) { w.editor().clear_selection(); }},
    {GLFW_KEY_HOME, kNone, "Home", "frame all", [](Workspace& w) { w.frame_all(); }},
    {GLFW_KEY_F, kNone, "F", "frame the selection (all when none)", [](Workspace& w) { w.frame_selected(); }},
    {GLFW_KEY_PERIOD, kNone, ". (keypad too)", "frame the selection", [](Workspace& w) { w.frame_selected(); }},
    {GLFW_KEY_1, kNone, "1", "front view (down the fingers)", [](Workspace& w) { w.set_view(view::NamedView::front); }},
    {GLFW_KEY_2, kNone, "2", "back view", [](Workspace& w) { w.set_view(view::NamedView::back); }},
    {GLFW_KEY_3, kNone, "3", "palm view", [](Workspace& w) { w.set_view(view::NamedView::palm); }},
    {GLFW_KEY_4, kNone, "4", "side view (thumb side)", [](Workspace& w) { w.set_view(view::NamedView::side); }},
    {GLFW_KEY_5, kNone, "5", "three-quarter view", [](Workspace& w) { w.set_view(view::NamedView::three_quarter); }},
    {GLFW_KEY_5, kShift, "Shift+5", "orthographic / perspective", [](Workspace& w) { w.toggle_orthographic(); }},
    {GLFW_KEY_T, kNone, "T", "the Timeline on/off", [](Workspace& w) { w.timeline_shown = !w.timeline_shown; }},
    {GLFW_KEY_SPACE, kNone, "Space", "play / pause the animation", [](Workspace& w) { w.toggle_play(); }},
    {GLFW_KEY_K, kCtrl, "Ctrl+K", "key the selected joint (all joints when none) at the timeline's cursor",
     [](Workspace& w) { w.key_here(false); }},
    {GLFW_KEY_W, kNone, "W", "wireframe on/off", [](Workspace& w) { w.display.wireframe = !w.display.wireframe; }},
    {GLFW_KEY_X, kNone, "X", "x-ray on/off", [](Workspace& w) { w.display.xray = !w.display.xray; }},
    {GLFW_KEY_H, kNone, "H", "heat map of the selected point on/off", [](Workspace& w) { w.display.heat = !w.display.heat; }},
    {GLFW_KEY_O, kNone, "O", "only the selected wrinkle's points on/off",
     [](Workspace& w) { w.display.only_wrinkle = !w.display.only_wrinkle; }},
    {GLFW_KEY_O, kShift, "Shift+O", "the selected wrinkle's influence on/off (its points, the skin it moves)",
     [](Workspace& w) { w.display.influence = !w.display.influence; }},
};

/// The keypad's digits choose views too.
int without_keypad(int key) {
  if (key == GLFW_KEY_KP_DECIMAL) return GLFW_KEY_PERIOD;
  return key >= GLFW_KEY_KP_0 && key <= GLFW_KEY_KP_9 ? key - GLFW_KEY_KP_0 + GLFW_KEY_0 : key;
}

bool is_enter(int key) { return key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER; }

/// The open modal's keys: Unsaved changes: S or Enter saves, D or N does not, Esc cancels.
/// Recovery: R or Enter recovers, K or Esc keeps the file. Error: Enter or Esc closes it. The
/// file dialog: Enter chooses the name typed, Esc closes it.
void dialog_key(int key, Workspace& w) {
  Dialogs& d = w.dialogs;
  if (d.error) {
    if (is_enter(key) || key == GLFW_KEY_ESCAPE) d.error.reset();
  } else if (d.unsaved) {
    if (key == GLFW_KEY_S || is_enter(key)) w.answer_unsaved(UnsavedAnswer::save);
    else if (key == GLFW_KEY_D || key == GLFW_KEY_N) w.answer_unsaved(UnsavedAnswer::discard);
    else if (key == GLFW_KEY_ESCAPE) w.answer_unsaved(UnsavedAnswer::cancel);
  } else if (d.recovery) {
    if (key == GLFW_KEY_R || is_enter(key)) w.recover();
    else if (key == GLFW_KEY_K || key == GLFW_KEY_ESCAPE) w.decline_recovery();
  } else if (d.confirm) {
    if (is_enter(key)) w.answer_confirmation(true);
    else if (key == GLFW_KEY_ESCAPE) w.answer_confirmation(false);
  } else if (d.file) {
    if (key == GLFW_KEY_ESCAPE) d.file.reset();
    else if (is_enter(key)) d.file->confirmed = true;
  }
}

}  // namespace

std::span<const Hotkey> hotkeys() { return kHotkeys; }

void apply_keys(const InputFrame& frame, bool typing, Workspace& workspace) {
  for (const InputEvent& event : frame.events) {
    if (event.type != InputEvent::Type::key) continue;
    const int key = without_keypad(event.key);
    const Modifiers m{event.modifiers.shift, event.modifiers.ctrl, event.modifiers.alt};
    if (key == GLFW_KEY_F12 && m == kNone) {
      workspace.request_screenshot(workspace.next_screenshot_path());
    } else if (workspace.dialogs.modal()) {
      dialog_key(key, workspace);
    } else if (workspace.dialogs.help && key == GLFW_KEY_ESCAPE) {
      workspace.dialogs.help = false;
    } else if (!typing) {
      for (const Hotkey& hotkey : kHotkeys)
        if (hotkey.key == key && hotkey.modifiers == m) {
          hotkey.run(workspace);
          break;
        }
    }
  }
}

}  // namespace handrig::ui
