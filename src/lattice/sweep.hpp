#pragma once
// The fused stream-collide sweep over the whole lattice (one AA-pattern step), as a free
// function on raw arrays so it can be compiled once per instruction set and picked at run time.
#include <atomic>
#include <cstddef>

#include "lattice/collide.hpp"
#include "lattice/params.hpp"

namespace rbcx::lattice {

// Which rows a sweep relaxes: all, only those the force field leaves at zero (row_slot < 0:
// they read no force, so they can go while the membrane's forces are still being spread), or
// only the forced ones.
enum class RowPart { all, unforced, forced };

template <class T>
struct SweepArgs {
  T* f = nullptr;              // 19 direction arrays, `stride` elements apart (shifted h = f - w),
                               // rows of `pitch` elements from x = 0 (padding after x = nx - 1)
  const T* force = nullptr;    // 3 component arrays, `stride` apart, or null
  const int* row_slot = nullptr;  // per row y + ny z: -1 = force zero there (the unforced
                                  // update), else the row's slot in `velocity`; null = every
                                  // row forced, no velocity kept
  T* velocity = nullptr;          // per slot 3 rows of `pitch` (u_x, u_y, u_z from x = 0): the
                                  // velocity each forced cell's collision used, or null
  std::size_t stride = 0;
  std::size_t pitch = 0;       // elements per row
  int nx = 0, ny = 0, nz = 0;
  bool walls = true;
  double wall_speed = 0.0;
  Forcing forcing = Forcing::guo;
  Rates<T> rates{};
  int threads = 1;
  bool odd = false;            // odd step of the AA pattern (neighbour access) or even (local)
  RowPart part = RowPart::all;
  // Null: the sweep opens its own parallel region of `threads`, rows split statically. Else the
  // calling thread, thread `me` of an enclosing region of `threads`, works through the z-planes
  // with the others (PlaneQueue): each row is relaxed once, by whichever thread, and rows are
  // independent, so the result is the same either way.
  struct PlaneQueue* planes = nullptr;
  int me = 0;
};

// The z-planes of one sweep shared by the threads of a region: thread t owns the t-th of
// `threads` contiguous segments and takes its planes from the front; a thread whose segment is
// done takes the other segments' planes from their backs. Contiguous runs keep the hardware
// prefetch streaming and leave the threads' planes adjacent only where segments meet (planes
// dealt out one by one were 20% slower at 56^3: neighbouring planes on two cores write each
// other's lines). Each segment is one 64-bit word, front and back, claimed by compare-and-swap.
struct PlaneQueue {
  static constexpr int max_threads = 64;
  std::atomic<unsigned long long> seg[max_threads];
  int count = 0;
  void reset(int nz, int threads) {
    count = threads < 1 ? 1 : (threads > max_threads ? max_threads : threads);
    for (int t = 0; t < count; ++t) {
      const unsigned long long lo = static_cast<unsigned long long>(nz) * t / count;
      const unsigned long long hi = static_cast<unsigned long long>(nz) * (t + 1) / count;
      seg[t].store(lo | hi << 32, std::memory_order_relaxed);
    }
  }
  // The next plane for thread me, or -1 when every plane is taken.
  int next(int me) {
    int z = take(me % count, true);
    for (int k = 1; z < 0 && k < count; ++k) z = take((me + k) % count, false);
    return z;
  }

 private:
  // A plane from the front or the back of segment s, or -1 if it has none left.
  int take(int s, bool front) {
    unsigned long long w = seg[s].load(std::memory_order_relaxed);
    for (;;) {
      const unsigned long long lo = w & 0xffffffffull, hi = w >> 32;
      if (lo >= hi) return -1;
      const unsigned long long nw = front ? ((lo + 1) | hi << 32) : (lo | (hi - 1) << 32);
      if (seg[s].compare_exchange_weak(w, nw, std::memory_order_relaxed)) return static_cast<int>(front ? lo : hi - 1);
    }
  }
};

// Runs one step with the fastest kernel this CPU supports (AVX-512 or AVX2; see sweep.cpp).
template <class T>
void sweep(const SweepArgs<T>& a);

// The instruction set sweep() picked: "avx512" or "avx2". RBCX_ISA=avx2 in the environment
// forces the AVX2 kernel (to compare, or to match results from a machine without AVX-512).
const char* sweep_isa();

namespace sweep_avx2 {
template <class T>
void run(const SweepArgs<T>& a);
}
namespace sweep_avx512 {
template <class T>
void run(const SweepArgs<T>& a);
}

}  // namespace rbcx::lattice
