#include "app/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace handrig::app {
namespace {

constexpr int kBarWidth = 30;

}  // namespace

ProgressBar::ProgressBar(std::string label, bool counted, std::FILE* out)
    : label_(std::move(label)), counted_(counted), out_(out), terminal_(::isatty(::fileno(out)) == 1) {}

ProgressBar::~ProgressBar() {
  if (terminal_ && started_ && !finished_) {
    std::fputc('\n', out_);
    std::fflush(out_);
  }
}

std::string ProgressBar::line(double done, double total, int percent, const std::string& stage) const {
  const int filled = static_cast<int>(std::floor(done * kBarWidth / total));
  std::string text = label_ + " [" + std::string(filled, '#') + std::string(kBarWidth - filled, '.') + "] ";
  if (counted_) {
    const std::string all = std::to_string(static_cast<long long>(std::llround(total)));
    const std::string part = std::to_string(static_cast<long long>(std::llround(done)));
    text += std::string(all.size() - std::min(all.size(), part.size()), ' ') + part + "/" + all + " ";
  }
  char number[8];
  std::snprintf(number, sizeof number, "%3d%%", percent);
  text += number;
  if (!stage.empty()) text += " " + stage;
  return text;
}

void ProgressBar::update(double done, double total, const std::string& stage) {
  if (finished_) return;
  total = total > 0 ? total : 1;
  done = std::clamp(done, 0.0, total);
  const bool last = done >= total;
  const int percent = static_cast<int>(std::floor(done * 100 / total));
  const int tenth = percent / 10;
  const std::string shown = line(done, total, percent, stage);
  const bool due = terminal_ ? shown != shown_ : !started_ || stage != stage_ || tenth > tenth_ || last;
  if (!due) return;
  started_ = true, finished_ = last;
  shown_ = shown, stage_ = stage, tenth_ = tenth;
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, " %.1f s", std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  std::string text = shown + seconds;
  if (terminal_) {
    width_ = std::max(width_, text.size());
    text = "\r" + text + std::string(width_ - text.size(), ' ');
  }
  if (!terminal_ || last) text += "\n";
  std::fputs(text.c_str(), out_);
  std::fflush(out_);
}

}  // namespace handrig::app
