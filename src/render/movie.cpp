#include "render/movie.hpp"

#include <csignal>
#include <stdexcept>

namespace rbcx::render {

namespace {
// Single quotes for the shell, with embedded quotes escaped.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

MovieWriter::MovieWriter(const std::string& path, int w, int h, double fps)
    : path_(path), partial_(path + ".partial.mp4"), width_(w), height_(h) {
  if (w % 2 || h % 2) throw std::runtime_error(path + ": yuv420p needs an even frame size, got " +
                                               std::to_string(w) + "x" + std::to_string(h));
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  const std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pixel_format rgba -video_size " + std::to_string(w) +
                          "x" + std::to_string(h) + " -framerate " + rate +
                          " -i - -c:v libx264 -preset veryfast -crf 20 -pix_fmt yuv420p -movflags +faststart " +
                          quoted(partial_);
  std::signal(SIGPIPE, SIG_IGN);  // a dead ffmpeg must give an error, not kill us
  pipe_ = popen(cmd.c_str(), "w");
  if (!pipe_) throw std::runtime_error(path + ": cannot start ffmpeg (is it installed?)");
}

MovieWriter::~MovieWriter() {
  if (pipe_) {
    pclose(pipe_);
    std::remove(partial_.c_str());
  }
}

void MovieWriter::add(const Image& img) {
  if (img.width != width_ || img.height != height_) throw std::runtime_error(path_ + ": frame size changed");
  if (std::fwrite(img.rgba.data(), 1, img.rgba.size(), pipe_) != img.rgba.size())
    throw std::runtime_error(path_ + ": ffmpeg stopped taking frames");
  ++frames_;
}

void MovieWriter::finish() {
  if (!pipe_) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0) {
    std::remove(partial_.c_str());
    throw std::runtime_error(path_ + ": ffmpeg failed (exit status " + std::to_string(status) + ")");
  }
  if (std::rename(partial_.c_str(), path_.c_str()) != 0) throw std::runtime_error(path_ + ": cannot rename into place");
}

}  // namespace rbcx::render
