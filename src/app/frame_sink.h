#pragma once
// Where `handrig render --animation / --turntable` puts its frames: numbered PNGs from a printf
// pattern (`frames/%04d.png`, numbered from 0; missing folders are made), or a movie (`clip.mp4`,
// `.mov`, `.webm`, `.mkv`) encoded by the system's ffmpeg, which reads raw RGBA frames through a
// pipe. Errors are InputError naming the output: a bad pattern, ffmpeg missing or failing.
#include <cstdio>
#include <memory>
#include <string>

#include "render/image.h"

namespace handrig::app {

class FrameSink {
 public:
  /// `out` as given on the command line; `width` x `height` pixels at `fps` frames a second.
  FrameSink(std::string out, int width, int height, double fps);
  ~FrameSink();  ///< closes a pipe that finish() did not (the movie is then incomplete)
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  /// Writes frame number `index` (0, 1, ... in order).
  void write(const render::Image& image, int index);
  /// Closes the movie and checks ffmpeg's exit status.
  void finish();

  /// Is `out` a movie (by its extension) rather than a PNG pattern?
  static bool is_movie(const std::string& out);
  /// The PNG path of frame `index` for a pattern with one %d / %0Nd; InputError otherwise.
  static std::string frame_path(const std::string& pattern, int index);
  /// The movie's folder is given and not there.
  static bool first_missing_folder(const std::string& out);

 private:
  std::string out_;
  int width_, height_;
  std::FILE* pipe_ = nullptr;
};

}  // namespace handrig::app
