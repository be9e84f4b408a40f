#pragma once
// The fused stream-collide sweep over the whole lattice (one AA-pattern step), as a free
// function on raw arrays so it can be compiled once per instruction set and picked at run time.
#include <cstddef>

#include "lattice/collide.hpp"
#include "lattice/params.hpp"

namespace rbcx::lattice {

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
