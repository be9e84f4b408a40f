#pragma once
// One writer per output folder. `rbcx run`, `rbcx play` and `rbcx serve` hold
// OUT/.rbcx-writer.lock (flock) while they write there, so a second one pointed at the same folder
// stops before it writes anything, instead of the two finishing each other's results.h5 (seen:
// two serve sessions on one --out, one failing to rename its file). The kernel drops the lock
// when the process ends, however it ends, so a killed run leaves no stale lock. The file holds
// the holder's pid and command, for the message. (A sweep's point folder has its own .lock,
// held by the sweep around its `rbcx run`; the two do not meet.)
#include <string>

namespace rbcx::app {

class FolderLock {
 public:
  // Creates the folder if needed. Throws std::runtime_error naming the folder and its holder.
  FolderLock(const std::string& dir, const std::string& command);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace rbcx::app
