// The AA-pattern sweep, compiled twice (CMake: -march=x86-64-v3 into namespace sweep_avx2,
// -march=x86-64-v4 with masked 512-bit vectors into sweep_avx512). The collision is
// compute-heavy enough (about 250 flops per cell) that vector width decides whether the step
// reaches the memory roofline, so both builds exist and sweep_dispatch.cpp picks one.
//
// Periodic x without wrapping: every row has a ghost cell at x = -1 and x = nx.
//  * Even step (local): before relaxing a row, the values that the previous odd step streamed
//    across the x boundary are taken from the ghosts into the real edge cells; after it, the
//    edge values the next odd step will stream across are copied into the ghosts.
//  * Odd step: the vector loop runs over x = 0..nx-1 and reads from / writes to x - 1 and x + 1
//    freely; the ghosts supply and absorb what crosses the boundary.
// Both fix-ups touch only the row being relaxed, so rows stay independent between threads.
#include <omp.h>

#include <utility>

#include "lattice/collide.hpp"
#include "lattice/d3q19.hpp"
#include "lattice/sweep.hpp"
#ifdef __AVX512F__
#include "lattice/simd512.hpp"
#endif


#ifndef RBCX_SWEEP_NS
#error "RBCX_SWEEP_NS must name the namespace of this build of the kernel"
#endif

namespace rbcx::lattice::RBCX_SWEEP_NS {

using namespace d3q19;

namespace {

inline int wrap(int a, int n) { return a < 0 ? a + n : (a >= n ? a - n : a); }

// Relaxes cells 0 <= x < nx of one row. src/dst: per direction, the (row, x-shift) pointer the
// value comes from / goes to; add_src/add_dst carry Ladd's wall term (only in wall rows).
// Keep: the velocity each collision used goes to U (3 rows, pitch apart), for the immersed
// boundary's interpolation, which then does not read the populations again.
template <class T, Forcing Fm, bool HasForce, bool Wall, bool Keep = false>
void relax_row(int nx, const T* const* src, T* const* dst, const T* add_src, const T* add_dst, const T* Fx,
               const T* Fy, const T* Fz, const Rates<T>& r, T* U = nullptr, std::size_t pitch = 0) {
  // Each cell reads and writes only its own 19 elements (the AA pattern's point), so the
  // iterations are independent.
#pragma GCC ivdep
  for (int x = 0; x < nx; ++x) {
    T h[Q];
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) h[i] = Wall ? src[i][x] + add_src[i] : src[i][x];
    T fx = T(0), fy = T(0), fz = T(0);
    if constexpr (HasForce) {
      fx = Fx[x];
      fy = Fy[x];
      fz = Fz[x];
    }
    const auto u = collide<T, Fm, HasForce>(h, fx, fy, fz, r);
    if constexpr (Keep) {
      U[x] = u.x;
      U[pitch + x] = u.y;
      U[2 * pitch + x] = u.z;
    }
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) dst[i][x] = Wall ? h[i] + add_dst[i] : h[i];
  }
}

#ifdef __AVX512F__
// Rows in whole cache lines, with explicit 512-bit vectors (simd512.hpp) through the same
// collide(): every row of the even step, and the odd step's rows away from the walls (the
// rest, 2 rows in ny, take relax_row above). In the odd step ten of the 19 populations come
// from the cell before or after along x; loaded as they lie, a vector load of them straddles
// two cache lines, and on this machine those loads cost the odd step a quarter of its speed
// (measured: the same sweep with x-aligned sources ran at the even step's rate; unaligned
// stores cost little). Here every load is of one aligned line, and a lane shift (valign) makes
// the values one cell on or back (Shift; the even step has none).
//
// In place, this stays exact: a population's slot is read by one cell and written by the one
// it streams to; the extra lanes an aligned line brings in belong to cells of this row (read
// before the row writes them, or not used), and beyond x = nx they are the row's padding.
//
// Nor may a line be loaded again right after the row stored into part of it: a load that
// overlaps an earlier, unaligned store only partly cannot be forwarded from the store and waits
// until the store is written (measured: that cost the double sweep at 2 threads a fifth). So
// the line a shifted population shares with the next vector is carried over in `carry`, as it
// was loaded before the store.
//
// src_line[i]: where population i of cell x comes from, without its x shift (-c_ix, applied
// here), aligned at x = 0.
template <int I, bool Shift, class T>
[[gnu::always_inline]] inline void start_carry(const T* p, simd::Vec<T>& carry) {
  using V = simd::Vec<T>;
  constexpr int s = Shift ? -c[I][0] : 0;
  if constexpr (s > 0) carry = V::load(p);
  else if constexpr (s < 0) carry = V::load(p - V::lanes);
}
template <int I, bool Shift, class T>
[[gnu::always_inline]] inline simd::Vec<T> load_shifted(const T* p, int x, simd::Vec<T>& carry) {
  using V = simd::Vec<T>;
  constexpr int s = Shift ? -c[I][0] : 0;
  if constexpr (s == 0) {
    return V::load(p + x);
  } else if constexpr (s > 0) {
    const V ahead = V::load(p + x + V::lanes);
    const V h = V::next(carry, ahead);
    carry = ahead;
    return h;
  } else {
    const V here = V::load(p + x);
    const V h = V::prev(carry, here);
    carry = here;
    return h;
  }
}
// The last, partial vector of a row: n < lanes cells, so a shift by +1 needs nothing from
// the next line (the ghost at x = nx is in the carried one); lanes at or beyond n are relaxed
// but not stored.
template <int I, bool Shift, class T>
[[gnu::always_inline]] inline simd::Vec<T> load_shifted_tail(const T* p, int x, typename simd::Vec<T>::mask m,
                                                             const simd::Vec<T>& carry) {
  using V = simd::Vec<T>;
  constexpr int s = Shift ? -c[I][0] : 0;
  if constexpr (s == 0) return V::loadu(m, p + x);
  else if constexpr (s > 0) return V::next(carry, V(T(0)));
  else return V::prev(carry, V::load(p + x));
}

// Measured at 128^3, 2 threads, best of three (MLUPS, forced double / float): none 197 / 353,
// 8 lines 215 / 408, 12 lines 216 / 405, 16 lines 213 / 385.
constexpr int prefetch_lines = 8;

// In both steps population i is written where population opposite(i) was read from (the AA
// pattern's in-place property), so the 19 line pointers serve loads and stores alike: half the
// pointers for the loop to keep.
template <class T, bool Shift, Forcing Fm, bool HasForce, bool Keep, int... I>
void relax_row_lines(int nx, T* const* line, const T* Fx, const T* Fy, const T* Fz, const Rates<T>& r, T* U,
                     std::size_t pitch, std::integer_sequence<int, I...>) {
  const T* const* src_line = line;
  using V = simd::Vec<T>;
  constexpr int L = V::lanes;
  const Rates<V> rv{r.omega_plus, r.omega_minus, r.src_plus, r.src_minus, r.half_omega_plus, r.half_omega_minus};
  V carry[Q];
  (start_carry<I, Shift, T>(src_line[I], carry[I]), ...);
  int x = 0;
  for (; x + L <= nx; x += L) {
    // Software prefetch, prefetch_lines ahead in every stream: the collision's few hundred
    // instructions per vector fill the core's window, so its loads would otherwise start late.
    // (Past the row's end it fetches the start of the next row, this thread's next.)
    (_mm_prefetch(reinterpret_cast<const char*>(src_line[I] + x + prefetch_lines * L), _MM_HINT_T0), ...);
    if constexpr (HasForce) {
      _mm_prefetch(reinterpret_cast<const char*>(Fx + x + prefetch_lines * L), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(Fy + x + prefetch_lines * L), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(Fz + x + prefetch_lines * L), _MM_HINT_T0);
    }
    V h[Q] = {load_shifted<I, Shift, T>(src_line[I], x, carry[I])...};
    V fx(T(0)), fy(T(0)), fz(T(0));
    if constexpr (HasForce) {
      fx = V::loadu(Fx + x);
      fy = V::loadu(Fy + x);
      fz = V::loadu(Fz + x);
    }
    const auto u = collide<V, Fm, HasForce>(h, fx, fy, fz, rv);
    if constexpr (Keep) {
      u.x.storeu(U + x);
      u.y.storeu(U + pitch + x);
      u.z.storeu(U + 2 * pitch + x);
    }
    (h[I].storeu(line[opposite(I)] + x + (Shift ? c[I][0] : 0)), ...);
  }
  if (x < nx) {
    const auto m = simd::first_lanes<T>(nx - x);
    V h[Q] = {load_shifted_tail<I, Shift, T>(src_line[I], x, m, carry[I])...};
    V fx(T(0)), fy(T(0)), fz(T(0));
    if constexpr (HasForce) {
      fx = V::loadu(m, Fx + x);
      fy = V::loadu(m, Fy + x);
      fz = V::loadu(m, Fz + x);
    }
    const auto u = collide<V, Fm, HasForce>(h, fx, fy, fz, rv);
    if constexpr (Keep) {
      u.x.storeu(m, U + x);
      u.y.storeu(m, U + pitch + x);
      u.z.storeu(m, U + 2 * pitch + x);
    }
    (h[I].storeu(m, line[opposite(I)] + x + (Shift ? c[I][0] : 0)), ...);
  }
}
#endif

template <class T, bool Odd, Forcing Fm, bool HasForce>
void sweep_impl(const SweepArgs<T>& a) {
  const int nx = a.nx, ny = a.ny, nz = a.nz;
  const int rows = ny * nz;
  T* const base = a.f;
  const std::size_t stride = a.stride;
  // Offset of cell x = 0 of row (y, z); x = -1 is one before it.
  const std::size_t first = a.first, pitch = a.pitch;
  auto row_of = [ny, first, pitch](int yy, int zz) {
    return pitch * (static_cast<std::size_t>(yy) + static_cast<std::size_t>(ny) * zz) + first;
  };
  auto arr = [base, stride](int i) { return base + static_cast<std::size_t>(i) * stride; };

  // Offsets of the odd step's neighbour rows from this row, for rows away from the y walls and
  // the z wrap (most rows): there the pointer set-up is 19 additions.
  std::ptrdiff_t row_step[Q];
  for (int i = 0; i < Q; ++i)
    row_step[i] = static_cast<std::ptrdiff_t>(pitch) * (c[i][1] + static_cast<std::ptrdiff_t>(ny) * c[i][2]);

#pragma omp parallel for schedule(static) num_threads(a.threads)
  for (int row = 0; row < rows; ++row) {
    const int y = row % ny, z = row / ny;
    const std::size_t here = row_of(y, z);
    const T* src[Q];
    T* dst[Q];
    T add_src[Q], add_dst[Q];
    bool wall_row = false;
    const bool plain = y > 0 && y < ny - 1 && z > 0 && z < nz - 1;
    if (!Odd || plain) {
#pragma GCC unroll 19
      for (int i = 0; i < Q; ++i) {
        if constexpr (Odd) {
          src[i] = arr(opposite(i)) + here - row_step[i] - c[i][0];
          dst[i] = arr(i) + here + row_step[i] + c[i][0];
        } else {
          // Even step: own slots in, opposite slots out.
          src[i] = arr(i) + here;
          dst[i] = arr(opposite(i)) + here;
        }
      }
    } else {
      for (int i = 0; i < Q; ++i) {
        add_src[i] = add_dst[i] = T(0);
        const int cx = c[i][0], cy = c[i][1], cz = c[i][2];
        // Population i arriving at x came from x - c_i (its opposite slot there), or bounced
        // off a wall back into this cell's own slot i.
        const int ys = y - cy;
        if (a.walls && (ys < 0 || ys >= ny)) {
          const double uw = ys < 0 ? -a.wall_speed : a.wall_speed;
          src[i] = arr(i) + here;
          add_src[i] = T(6.0 * w[i] * cx * uw);
          wall_row = true;
        } else {
          src[i] = arr(opposite(i)) + row_of(wrap(ys, ny), wrap(z - cz, nz)) - cx;
        }
        // Post-collision population i goes to x + c_i, slot i, or bounces back into this
        // cell's opposite slot.
        const int yd = y + cy;
        if (a.walls && (yd < 0 || yd >= ny)) {
          const double uw = yd < 0 ? -a.wall_speed : a.wall_speed;
          dst[i] = arr(opposite(i)) + here;
          add_dst[i] = T(-6.0 * w[i] * cx * uw);
          wall_row = true;
        } else {
          dst[i] = arr(i) + row_of(wrap(yd, ny), wrap(z + cz, nz)) + cx;
        }
      }
    }
    if constexpr (!Odd) {
      // Take in what the last odd step streamed across x (into the ghosts); a slot refilled
      // by a wall bounce was written straight into the real cell.
#pragma GCC unroll 19
      for (int i = 1; i < Q; ++i) {
        const int ys = y - c[i][1];
        if (a.walls && (ys < 0 || ys >= ny)) continue;
        T* p = arr(i) + here;
        if (c[i][0] == 1) p[0] = p[nx];
        if (c[i][0] == -1) p[nx - 1] = p[-1];
      }
    }
    const T* Fx = nullptr;
    const T* Fy = nullptr;
    const T* Fz = nullptr;
    if constexpr (HasForce) {
      Fx = a.force + here;
      Fy = a.force + stride + here;
      Fz = a.force + 2 * stride + here;
    }
    // A row the force field leaves at zero takes the unforced update: three arrays fewer to
    // read (most of the box, when the force is a cell's). A forced row with a slot keeps the
    // velocity its collisions used.
    const int slot = a.row_slot ? a.row_slot[row] : 0;
    T* U = a.row_slot && a.velocity && slot >= 0 ? a.velocity + 3 * pitch * static_cast<std::size_t>(slot) : nullptr;
#ifdef __AVX512F__
    if (!wall_row) {
      // The line of population i's source, without its x shift: aligned at x = 0.
      T* line[Q];
#pragma GCC unroll 19
      for (int i = 0; i < Q; ++i) line[i] = dst[opposite(i)] - (Odd ? c[opposite(i)][0] : 0);
      constexpr auto dirs = std::make_integer_sequence<int, Q>{};
      if (HasForce && slot < 0)
        relax_row_lines<T, Odd, Fm, false, false>(nx, line, nullptr, nullptr, nullptr, a.rates, nullptr, 0, dirs);
      else if (U)
        relax_row_lines<T, Odd, Fm, HasForce, true>(nx, line, Fx, Fy, Fz, a.rates, U, pitch, dirs);
      else
        relax_row_lines<T, Odd, Fm, HasForce, false>(nx, line, Fx, Fy, Fz, a.rates, nullptr, 0, dirs);
    } else
#endif
    if (HasForce && slot < 0) {
      if (wall_row)
        relax_row<T, Fm, false, true>(nx, src, dst, add_src, add_dst, nullptr, nullptr, nullptr, a.rates);
      else
        relax_row<T, Fm, false, false>(nx, src, dst, add_src, add_dst, nullptr, nullptr, nullptr, a.rates);
    } else if (U) {
      if (wall_row)
        relax_row<T, Fm, HasForce, true, true>(nx, src, dst, add_src, add_dst, Fx, Fy, Fz, a.rates, U, pitch);
      else
        relax_row<T, Fm, HasForce, false, true>(nx, src, dst, add_src, add_dst, Fx, Fy, Fz, a.rates, U, pitch);
    } else if (wall_row) {
      relax_row<T, Fm, HasForce, true>(nx, src, dst, add_src, add_dst, Fx, Fy, Fz, a.rates);
    } else {
      relax_row<T, Fm, HasForce, false>(nx, src, dst, add_src, add_dst, Fx, Fy, Fz, a.rates);
    }
    if constexpr (!Odd) {
      // Give out what the next odd step will stream across x: slot j of the edge cell that an
      // upwind neighbour beyond the boundary reads.
#pragma GCC unroll 19
      for (int j = 1; j < Q; ++j) {
        T* p = arr(j) + here;
        if (c[j][0] == -1) p[-1] = p[nx - 1];
        if (c[j][0] == 1) p[nx] = p[0];
      }
    }
  }
}

}  // namespace

// One instantiation per (parity, forcing, force present): no branch inside the cell loop.
template <class T>
void run(const SweepArgs<T>& a) {
  const bool F = a.force != nullptr;
  if (a.forcing == Forcing::guo) {
    if (F) a.odd ? sweep_impl<T, true, Forcing::guo, true>(a) : sweep_impl<T, false, Forcing::guo, true>(a);
    else a.odd ? sweep_impl<T, true, Forcing::guo, false>(a) : sweep_impl<T, false, Forcing::guo, false>(a);
  } else {
    if (F) a.odd ? sweep_impl<T, true, Forcing::luo, true>(a) : sweep_impl<T, false, Forcing::luo, true>(a);
    else a.odd ? sweep_impl<T, true, Forcing::luo, false>(a) : sweep_impl<T, false, Forcing::luo, false>(a);
  }
}

template void run<double>(const SweepArgs<double>&);
template void run<float>(const SweepArgs<float>&);

}  // namespace rbcx::lattice::RBCX_SWEEP_NS
