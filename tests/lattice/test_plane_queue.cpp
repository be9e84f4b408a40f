// The z-planes a shared sweep hands out (lattice::PlaneQueue): each to exactly one thread. Label
// threads: TSan watches the compare-and-swap claims.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "lattice/sweep.hpp"

using namespace rbcx;

// Every plane goes to exactly one thread, whichever segment it is in and however the threads
// race (more threads than segments have planes, too).
TEST(PlaneQueue, HandsOutEveryPlaneOnce) {
  for (int nz : {1, 5, 37, 64}) {
    for (int threads : {1, 2, 3, 8}) {
      lattice::PlaneQueue q;
      q.reset(nz, threads);
      std::vector<std::atomic<int>> seen(static_cast<std::size_t>(nz));
      std::vector<std::thread> pool;
      for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
          for (int z = q.next(t); z >= 0; z = q.next(t)) seen[static_cast<std::size_t>(z)].fetch_add(1);
        });
      for (std::thread& th : pool) th.join();
      for (int z = 0; z < nz; ++z) EXPECT_EQ(seen[static_cast<std::size_t>(z)].load(), 1) << "nz " << nz << " threads " << threads << " z " << z;
    }
  }
}
