#pragma once
// Runs the real `handrig` binary (HANDRIG_EXE) as a user would, for the command-line tests.
#include <filesystem>
#include <string>
#include <vector>

namespace handrig::cli_test {

/// What one run of handrig did.
struct RunResult {
  int status = -1;  ///< exit status; -1 if it did not exit normally (killed by a signal)
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs handrig with `args` (each passed as one word, shell-quoted).
RunResult run_handrig(const std::vector<std::string>& args);

/// A fresh folder for one test's files, removed afterwards.
class TempDir {
 public:
  /// `tag` tells apart several folders of one test.
  explicit TempDir(const std::string& tag = "files");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// The whole text of a file.
std::string read_file(const std::string& path);

/// A file of the source tree, e.g. source_path("tests/data/jobs/good.job.json").
inline std::string source_path(const std::string& relative) { return std::string(HANDRIG_SOURCE_DIR) + "/" + relative; }

}  // namespace handrig::cli_test
