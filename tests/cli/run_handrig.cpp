#include "run_handrig.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace handrig::cli_test {
namespace {

std::string shell_quote(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) {
    if (c == '\'')
      quoted += "'\\''";
    else
      quoted += c;
  }
  return quoted + "'";
}

}  // namespace

TempDir::TempDir(const std::string& tag) {
  std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  for (char& c : name)
    if (c == '/') c = '_';
  path_ =
      std::filesystem::temp_directory_path() / ("handrig-cli-" + std::to_string(::getpid()) + "-" + name + "-" + tag);
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

RunResult run_handrig(const std::vector<std::string>& args) {
  const TempDir capture("capture");
  std::string command = shell_quote(HANDRIG_EXE);
  for (const std::string& a : args) command.append(" ").append(shell_quote(a));
  command.append(" >").append(shell_quote(capture / "stdout"));
  command.append(" 2>").append(shell_quote(capture / "stderr")).append(" </dev/null");
  const int raw = std::system(command.c_str());
  RunResult run;
  run.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  run.out = read_file(capture / "stdout");
  run.err = read_file(capture / "stderr");
  return run;
}

}  // namespace handrig::cli_test
