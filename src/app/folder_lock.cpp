#include "app/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace rbcx::app {

FolderLock::FolderLock(const std::string& dir, const std::string& command) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/.rbcx-writer.lock";
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  int r;
  while ((r = flock(fd_, LOCK_EX | LOCK_NB)) != 0 && errno == EINTR) {
  }
  if (r != 0) {
    const int why = errno;
    char holder[256] = {};
    const ssize_t n = pread(fd_, holder, sizeof holder - 1, 0);
    close(fd_);
    fd_ = -1;
    if (why != EWOULDBLOCK) throw std::runtime_error(path + ": cannot lock (" + std::strerror(why) + ")");
    std::string who = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "another rbcx";
    while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
    throw std::runtime_error(dir + " is being written by " + who +
                             "; give this one another --out, or stop that one first (nothing was written)");
  }
  // Who holds it, for a second one's message.
  const std::string me = "pid " + std::to_string(getpid()) + " (rbcx " + command + ")\n";
  if (ftruncate(fd_, 0) == 0 && pwrite(fd_, me.data(), me.size(), 0) < 0) {
    // The lock holds without the note; only the message would be vaguer.
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) close(fd_);  // releases the lock
}

}  // namespace rbcx::app
