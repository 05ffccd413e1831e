#pragma once
// The lines of handrig's progress bar (src/app/progress_bar.h) in captured stderr, parsed:
//   LABEL [###...] DONE/TOTAL PCT% STAGE ELAPSED s   (DONE/TOTAL and STAGE when there are any)
#include <string>
#include <vector>

namespace handrig::cli_test {

struct ProgressLine {
  int filled = 0;     ///< '#' of the bar's 30
  long done = -1;     ///< -1 without DONE/TOTAL
  long total = -1;
  int percent = 0;
  std::string stage;  ///< "" for none
};

/// Every line of `err` that starts with `label` and " [", parsed; a line that starts so but does
/// not parse is a test failure (named with the line).
std::vector<ProgressLine> progress_lines(const std::string& err, const std::string& label);

/// The non-terminal rule: each line after the first changes the stage, or is in a later tenth
/// of the work, or is the end (100%); the last is the end. Fails the test naming the first line
/// that breaks it.
void expect_log_progress(const std::vector<ProgressLine>& lines);

}  // namespace handrig::cli_test
