#pragma once
// Cores the solver lends to other work of its process while that work runs: `rbcx serve`'s
// renderer and JPEG encoder borrow one each for a frame. The session's steps then run on the
// threads left (sim::Simulation::lend_threads). On a machine with as many solver threads as
// cores, a renderer that takes a core for a few milliseconds otherwise holds the thread it
// displaced, and the other solver threads wait for that one at every barrier of the step: the
// viewer cost the solver 2-3 times its own CPU time (issue 17).
#include <atomic>

namespace rbcx::run {

class CoreLoan {
 public:
  // Held while the borrowed core is in use (a scope: the core comes back however it ends).
  class Borrow {
   public:
    explicit Borrow(CoreLoan& l) : l_(l) { l_.n_.fetch_add(1, std::memory_order_relaxed); }
    ~Borrow() { l_.n_.fetch_sub(1, std::memory_order_relaxed); }
    Borrow(const Borrow&) = delete;
    Borrow& operator=(const Borrow&) = delete;

   private:
    CoreLoan& l_;
  };
  int lent() const { return n_.load(std::memory_order_relaxed); }

 private:
  std::atomic<int> n_{0};
};

}  // namespace rbcx::run
