#include "app/frame_sink.h"

#include <cctype>
#include <csignal>
#include <filesystem>
#include <sys/wait.h>

#include "dffd/error.h"

namespace handrig::app {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// `text` as one shell word.
std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

bool FrameSink::is_movie(const std::string& out) {
  return ends_with(out, ".mp4") || ends_with(out, ".mov") || ends_with(out, ".webm") || ends_with(out, ".mkv");
}

std::string FrameSink::frame_path(const std::string& pattern, int index) {
  const std::string problem = "--out " + pattern + ": frames need a pattern with one %d or %0Nd (e.g. frames/%04d.png) or a movie (.mp4)";
  const std::size_t at = pattern.find('%');
  if (at == std::string::npos || !ends_with(pattern, ".png")) throw InputError(problem);
  std::size_t k = at + 1;
  int width = 0;
  bool zero = false;
  if (k < pattern.size() && pattern[k] == '0') zero = true, ++k;
  while (k < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[k])) && width < 100) width = width * 10 + (pattern[k++] - '0');
  if (k >= pattern.size() || pattern[k] != 'd' || pattern.find('%', k) != std::string::npos || width > 12) throw InputError(problem);
  std::string number = std::to_string(index);
  if (static_cast<int>(number.size()) < width) number = std::string(width - number.size(), zero ? '0' : ' ') + number;
  return pattern.substr(0, at) + number + pattern.substr(k + 1);
}

FrameSink::FrameSink(std::string out, int width, int height, double fps) : out_(std::move(out)), width_(width), height_(height) {
  namespace fs = std::filesystem;
  if (!is_movie(out_)) {
    const fs::path first = frame_path(out_, 0);  // checks the pattern before any rendering
    if (first.has_parent_path()) fs::create_directories(first.parent_path());
    return;
  }
  if (first_missing_folder(out_)) throw InputError("--out " + out_ + ": the folder " + fs::path(out_).parent_path().string() + " does not exist");
  std::signal(SIGPIPE, SIG_IGN);  // ffmpeg failing shows as a failed write, not a killed handrig
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  // Even sizes for yuv420p: the pad adds one row or column when needed.
  const std::string command = "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s " + std::to_string(width) + "x" +
                              std::to_string(height) + " -r " + rate + " -i - -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -pix_fmt yuv420p " +
                              shell_quoted(out_);
  pipe_ = ::popen(command.c_str(), "w");
  if (!pipe_) throw InputError("--out " + out_ + ": cannot start ffmpeg (is it installed?)");
}

bool FrameSink::first_missing_folder(const std::string& out) {
  const std::filesystem::path parent = std::filesystem::path(out).parent_path();
  return !parent.empty() && !std::filesystem::is_directory(parent);
}

FrameSink::~FrameSink() {
  if (pipe_) ::pclose(pipe_);
}

void FrameSink::write(const render::Image& image, int index) {
  if (image.width != width_ || image.height != height_) throw InputError("--out " + out_ + ": a frame of another size");
  if (!pipe_) return render::write_png(image, frame_path(out_, index));
  if (std::fwrite(image.rgba.data(), 1, image.rgba.size(), pipe_) != image.rgba.size())
    throw InputError("--out " + out_ + ": ffmpeg stopped reading at frame " + std::to_string(index) + " (see its message above)");
}

void FrameSink::finish() {
  if (!pipe_) return;
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const int code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    throw InputError("--out " + out_ + ": ffmpeg failed" + (code == 127 ? std::string(" (not installed?)") : " with status " + std::to_string(code)));
  }
}

}  // namespace handrig::app
