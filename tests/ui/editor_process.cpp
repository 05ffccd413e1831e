#include "editor_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace handrig::ui_test {
namespace {
namespace fs = std::filesystem;

/// The output of a shell command, trailing newline removed.
std::string output_of(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::string out;
  std::array<char, 256> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

void xdotool(const std::string& args) {
  const std::string command = "xdotool " + args;
  if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
}

bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return true;
}

EditorProcess::EditorProcess(const std::string& rig, int width, int height, const std::string& log, bool rig_argument)
    : width_(width), height_(height), rig_(rig) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  std::vector<std::string> words = {HANDRIG_EXE, rig, "--size", size};
  if (!rig_argument) words.erase(words.begin() + 1);
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  // Every editor starts from the default user settings (its own empty config folder), so that
  // one test's view or display toggles never reach the next.
  static int launches = 0;
  fs::path config = fs::temp_directory_path() / ("handrig-ui-config-" + std::to_string(::getpid()) + "-" + std::to_string(++launches));
  fs::remove_all(config);
  if (const char* kept = std::getenv("HANDRIG_UI_KEEP_CONFIG"); kept && *kept) config = kept;  // a test of what is kept between runs
  ::setenv("XDG_CONFIG_HOME", config.c_str(), 1);
  const int error = posix_spawn(&pid_, HANDRIG_EXE, &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (error != 0) throw std::runtime_error("cannot start " + std::string(HANDRIG_EXE));
  const std::string name = "handrig — " + fs::path(rig).filename().string();
  window_ = output_of("timeout 30 xdotool search --sync --name '" + name + "' | head -n 1");
  if (window_.empty()) throw std::runtime_error("the editor's window \"" + name + "\" did not appear; see " + log);
  point_inside();
}

EditorProcess::~EditorProcess() {
  if (running()) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

bool EditorProcess::running() {
  if (status_) return false;
  int raw = 0;
  if (waitpid(pid_, &raw, WNOHANG) == 0) return true;
  status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return false;
}

std::optional<int> EditorProcess::wait_exit(std::chrono::milliseconds timeout) {
  wait_until([&] { return !running(); }, timeout);
  return status_;
}

std::string EditorProcess::title() const { return output_of("xdotool getwindowname " + window_); }

void EditorProcess::point_inside() {
  xdotool("mousemove --window " + window_ + " " + std::to_string(width_ / 2) + " " + std::to_string(height_ * 9 / 10));
}

void EditorProcess::key(const std::string& chord) { xdotool("key --clearmodifiers " + chord); }

void EditorProcess::type(const std::string& text) { xdotool("type --delay 50 '" + text + "'"); }

void EditorProcess::click(int x, int y, const std::string& modifier) {
  std::string args = "mousemove --window " + window_ + " " + std::to_string(x) + " " + std::to_string(y) + " sleep 0.2";
  if (!modifier.empty()) args += " keydown " + modifier;
  args += " click 1";
  if (!modifier.empty()) args += " keyup " + modifier;
  xdotool(args);
}

void EditorProcess::drag(int x0, int y0, int x1, int y1, const std::string& modifier, int steps) {
  std::string args = "mousemove --window " + window_ + " " + std::to_string(x0) + " " + std::to_string(y0) + " sleep 0.2";
  if (!modifier.empty()) args += " keydown " + modifier;
  args += " mousedown 1";
  for (int k = 1; k <= steps; ++k)
    args += " sleep 0.05 mousemove --window " + window_ + " " + std::to_string(x0 + (x1 - x0) * k / steps) + " " +
            std::to_string(y0 + (y1 - y0) * k / steps);
  args += " sleep 0.2 mouseup 1";
  if (!modifier.empty()) args += " keyup " + modifier;
  xdotool(args);
}

void EditorProcess::press(int x, int y) {
  xdotool("mousemove --window " + window_ + " " + std::to_string(x) + " " + std::to_string(y) + " sleep 0.2 mousedown 1");
}

void EditorProcess::move_to(int x, int y) {
  xdotool("sleep 0.05 mousemove --window " + window_ + " " + std::to_string(x) + " " + std::to_string(y));
}

void EditorProcess::release() { xdotool("sleep 0.2 mouseup 1"); }

std::string EditorProcess::screenshot(bool holding_button) {
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "-shot-%03d.png", ++shots_);
  const fs::path rig(rig_);
  const std::string stem = rig.filename().string().substr(0, rig.filename().string().find('.'));
  const std::string path = (rig.parent_path() / (stem + suffix)).string();
  if (holding_button) xdotool("key F12");
  else key("F12");
  // Written once the frame is drawn; wait until its size settles.
  std::uintmax_t size = 0;
  const bool written = wait_until([&] {
    std::error_code e;
    const std::uintmax_t now = fs::file_size(path, e);
    const bool settled = !e && now > 0 && now == size;
    size = e ? 0 : now;
    return settled;
  });
  if (!written) throw std::runtime_error("no screenshot at " + path);
  return path;
}

}  // namespace handrig::ui_test
