#pragma once
// Movies through ffmpeg: frames go down a pipe as raw RGBA (already top-down) and come out as
// H.264 in yuv420p, the format every player opens. The file is encoded as NAME.partial.mp4 and
// renamed when ffmpeg succeeds, so a failed encode never replaces a good movie.
#include <cstdio>
#include <string>

#include "render/image.hpp"

namespace rbcx::render {

class MovieWriter {
 public:
  // Throws std::runtime_error if ffmpeg cannot be started.
  MovieWriter(const std::string& path, int width, int height, double fps);
  ~MovieWriter();  // abandons an unfinished movie (deletes the partial file)
  MovieWriter(const MovieWriter&) = delete;
  MovieWriter& operator=(const MovieWriter&) = delete;
  void add(const Image& img);
  // Closes the pipe, waits for ffmpeg and renames the file; throws if ffmpeg failed.
  void finish();
  long frames() const { return frames_; }

 private:
  std::string path_, partial_;
  int width_, height_;
  std::FILE* pipe_ = nullptr;
  int child_ = -1;  // ffmpeg's process id
  long frames_ = 0;
};

}  // namespace rbcx::render
