// Fix 2 of issue 19, its other half, in the real window: with nothing changing (no input, no
// worker, no playback) the editor waits for events and takes almost no CPU, read from the kernel's
// count of the process's CPU time over a few idle seconds.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <unistd.h>

#include "window_test.h"

namespace handrig::ui_test {
namespace {

/// User plus system CPU time of process `pid` in seconds (/proc/PID/stat fields 14 and 15).
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream fields(stat.substr(stat.rfind(')') + 2));  // past "pid (name) "
  std::string field;
  long ticks = 0;
  for (int k = 3; k <= 15 && fields >> field; ++k)
    if (k >= 14) ticks += std::stol(field);
  return static_cast<double>(ticks) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

class IdleWindow : public FingerWindowTest {};

TEST_F(IdleWindow, AnEditorLeftAloneTakesAlmostNoCpu) {
  auto editor = start();
  editor->key("2");  // an input, then its few frames after it
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const double before = cpu_seconds(editor->pid());
  // The point is that nothing happens: a bare wait.
  constexpr double kIdle = 4;
  std::this_thread::sleep_for(std::chrono::duration<double>(kIdle));
  const double used = cpu_seconds(editor->pid()) - before;
  EXPECT_LT(used, 0.05 * kIdle) << "the idle editor took " << used << " s of CPU in " << kIdle << " s";
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

}  // namespace
}  // namespace handrig::ui_test
