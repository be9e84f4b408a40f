#include "render/movie.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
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
  // Not popen: ffmpeg must not inherit this process's other descriptors (an open HDF5 file
  // keeps its lock while any copy of its descriptor lives), so the child closes them all.
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error(path + ": cannot make a pipe for ffmpeg");
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    throw std::runtime_error(path + ": cannot start ffmpeg");
  }
  if (pid == 0) {
    dup2(fds[0], STDIN_FILENO);
    const long max_fd = sysconf(_SC_OPEN_MAX);
    for (int fd = 3; fd < (max_fd > 0 ? max_fd : 1024); ++fd) close(fd);
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[0]);
  fcntl(fds[1], F_SETFD, FD_CLOEXEC);  // and later children do not inherit this end
  child_ = pid;
  pipe_ = fdopen(fds[1], "w");
  if (!pipe_) throw std::runtime_error(path + ": cannot start ffmpeg (is it installed?)");
}

namespace {
// Closes the pipe and waits for ffmpeg; its exit status (-1 if it did not exit normally).
int close_and_wait(std::FILE*& pipe, int& child) {
  std::fclose(pipe);
  pipe = nullptr;
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  child = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

MovieWriter::~MovieWriter() {
  if (pipe_) {
    close_and_wait(pipe_, child_);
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
  const int status = close_and_wait(pipe_, child_);
  if (status != 0) {
    std::remove(partial_.c_str());
    throw std::runtime_error(path_ + ": ffmpeg failed (exit status " + std::to_string(status) + ")");
  }
  if (std::rename(partial_.c_str(), path_.c_str()) != 0) throw std::runtime_error(path_ + ": cannot rename into place");
}

}  // namespace rbcx::render
