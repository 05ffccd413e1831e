#pragma once
// The real `handrig` editor (HANDRIG_EXE) in its own process, driven with real X input through
// xdotool on the display the tests run in (xvfb-run). Waits are polls with deadlines, never bare
// sleeps, except where the point is that nothing happens.
#include <sys/types.h>

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace handrig::ui_test {

/// Runs `xdotool ARGS`; throws std::runtime_error when it fails.
void xdotool(const std::string& args);

/// Polls `done` every 50 ms until it holds or `timeout` passes; returns whether it held.
bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds timeout = std::chrono::seconds(20));

class EditorProcess {
 public:
  /// Starts `handrig RIG --size WxH` (stdout and stderr go to `log`) and waits for its window,
  /// titled after `rig`; with `rig_argument` false it starts `handrig --size WxH`, which opens
  /// `rig` by default. Throws std::runtime_error when the window does not appear.
  EditorProcess(const std::string& rig, int width, int height, const std::string& log, bool rig_argument = true);
  /// Kills the editor if it still runs.
  ~EditorProcess();
  EditorProcess(const EditorProcess&) = delete;
  EditorProcess& operator=(const EditorProcess&) = delete;

  /// Key chords as xdotool names them ("2", "ctrl+s", "Escape"), pointer kept over the window so
  /// that it has the keyboard.
  void key(const std::string& chord);
  /// Types `text` (into the focused text field).
  void type(const std::string& text);
  /// A left click at window pixel (x, y), with modifier keys held (xdotool names: "shift", "ctrl").
  void click(int x, int y, const std::string& modifier = "");
  /// A left-button drag from (x0, y0) to (x1, y1) in `steps` moves, `modifier` held.
  void drag(int x0, int y0, int x1, int y1, const std::string& modifier = "", int steps = 8);
  /// A left-button press at (x, y), moves with the button held, and its release, for a drag that
  /// follows a path or takes screenshots on the way.
  void press(int x, int y);
  void move_to(int x, int y);
  void release();
  /// F12 (the editor's quick screenshot) and waits for the PNG; returns its path. With
  /// `holding_button` the key goes without xdotool's --clearmodifiers, which would release a
  /// mouse button held for a drag.
  std::string screenshot(bool holding_button = false);

  std::string title() const;
  /// The editor's process ID.
  pid_t pid() const { return pid_; }
  bool running();
  /// Waits for the editor to exit; its exit status, or nullopt when it still runs after `timeout`.
  std::optional<int> wait_exit(std::chrono::milliseconds timeout = std::chrono::seconds(20));

 private:
  void point_inside();

  int width_, height_;
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::string window_;
  std::string rig_;
  int shots_ = 0;
};

}  // namespace handrig::ui_test
