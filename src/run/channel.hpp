#pragma once
// The hand-over of frames from the solver thread to the renderer. The producer fills a frame of
// its own and the lock is held only to move it in or out (a move of a few vectors). Lossless
// mode (recordings): the producer waits while `depth` frames are unread, so no frame is lost and
// the same recording gives the same frames. Latest mode (interactive): an unread frame is
// replaced by the newer one and counted as dropped.
#include <condition_variable>
#include <deque>
#include <mutex>

namespace rbcx::run {

template <class T>
class Channel {
 public:
  explicit Channel(bool lossless, std::size_t depth = 2) : lossless_(lossless), depth_(depth ? depth : 1) {}

  // False if the channel was closed (the consumer went away).
  bool publish(T&& item) {
    std::unique_lock<std::mutex> l(m_);
    if (lossless_) cv_.wait(l, [&] { return closed_ || q_.size() < depth_; });
    if (closed_) return false;
    if (!lossless_ && !q_.empty()) {
      q_.clear();
      ++dropped_;
    }
    q_.push_back(std::move(item));
    cv_.notify_all();
    return true;
  }
  // Waits for an item; false once the channel is closed and empty.
  bool take(T& out) {
    std::unique_lock<std::mutex> l(m_);
    cv_.wait(l, [&] { return closed_ || !q_.empty(); });
    if (q_.empty()) return false;
    out = std::move(q_.front());
    q_.pop_front();
    cv_.notify_all();
    return true;
  }
  // The next item if there is one, without waiting. `closed` tells whether none will come.
  bool try_take(T& out, bool* closed = nullptr) {
    std::lock_guard<std::mutex> g(m_);
    if (closed) *closed = closed_ && q_.empty();
    if (q_.empty()) return false;
    out = std::move(q_.front());
    q_.pop_front();
    cv_.notify_all();
    return true;
  }
  // No more items will come (producer) or be taken (consumer); wakes both sides.
  void close() {
    std::lock_guard<std::mutex> g(m_);
    closed_ = true;
    cv_.notify_all();
  }
  long dropped() const {
    std::lock_guard<std::mutex> g(m_);
    return dropped_;
  }

 private:
  const bool lossless_;
  const std::size_t depth_;
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::deque<T> q_;
  bool closed_ = false;
  long dropped_ = 0;
};

}  // namespace rbcx::run
