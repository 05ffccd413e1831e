#pragma once
// The progress line of a long command on stderr (autorig, render's frames), one format for all:
//   LABEL [##########....................] DONE/TOTAL PCT% STAGE ELAPSED s
// (DONE/TOTAL only for counted work such as frames; STAGE only when there is one; ELAPSED since
// the bar was made). On a terminal the line is redrawn in place ('\r') whenever what it shows
// changes. Elsewhere (a file, a pipe, a log) it is written as whole lines and only at the first
// update, at each change of stage, each time another tenth of the work is done, and at the end:
// no '\r', a dozen lines or so whatever the amount of work.
#include <chrono>
#include <cstdio>
#include <string>

namespace handrig::app {

class ProgressBar {
 public:
  /// `label` starts every line; `counted`: show DONE/TOTAL as whole numbers (else only the
  /// percentage, for work measured as a fraction); `out`: where it goes, a terminal or not as
  /// isatty says.
  explicit ProgressBar(std::string label, bool counted, std::FILE* out = stderr);
  /// On a terminal, a bar left unfinished (the command failed) gets its newline.
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// `done` of `total` (total > 0; done clamped to [0, total]) in `stage` ("" for none).
  /// done == total ends the bar: its last line is shown, later updates show nothing.
  void update(double done, double total, const std::string& stage = "");

 private:
  std::string line(double done, double total, int percent, const std::string& stage) const;

  std::string label_;
  bool counted_;
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  bool started_ = false, finished_ = false;
  std::string shown_;   ///< what the last line showed, without its time
  std::string stage_;   ///< the stage of the last line
  int tenth_ = -1;      ///< the tenths of the work done at the last line
  std::size_t width_ = 0;  ///< the longest line drawn on the terminal (a shorter one is padded over it)
};

}  // namespace handrig::app
