// The AA-pattern sweep, compiled twice (CMake: -march=x86-64-v3 into namespace sweep_avx2,
// -march=x86-64-v4 with masked 512-bit vectors into sweep_avx512). The collision is
// compute-heavy enough (about 250 flops per cell) that vector width decides whether the step
// reaches the memory roofline, so both builds exist and sweep_dispatch.cpp picks one.
//
// Periodic x at the row's ends: a row holds just its nx cells, and the odd step, the one that
// streams, takes what crosses x = 0 or x = nx - 1 from the row's other end. Each slot of a row
// is read and written by one cell only (the AA pattern's in-place property holds with the wrap
// too: cell x reads and writes element wrap(x - c_ix) of the line it takes population i from),
// so rows stay independent between threads and the order within a row does not matter.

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

// Relaxes cells x0 <= x < x1 of one row (no wrap: the caller gives the edge cells pointers
// of their own). src/dst: per direction, the (row, x-shift) pointer the
// value comes from / goes to; add_src/add_dst carry Ladd's wall term (only in wall rows).
// Keep: the velocity each collision used goes to U (3 rows, pitch apart), for the immersed
// boundary's interpolation, which then does not read the populations again.
template <class T, Forcing Fm, bool HasForce, bool Wall, bool Keep = false>
void relax_row(int x0, int x1, const T* const* src, T* const* dst, const T* add_src, const T* add_dst, const T* Fx,
               const T* Fy, const T* Fz, const Rates<T>& r, T* U = nullptr, std::size_t pitch = 0) {
  // Each cell reads and writes only its own 19 elements (the AA pattern's point), so the
  // iterations are independent.
#pragma GCC ivdep
  for (int x = x0; x < x1; ++x) {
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
// from the cell before or after along x, and go to the cell after or before: their loads and
// stores are one element off the line (measured against the ghost-cell layout's aligned loads
// with the neighbouring line carried in a register and a lane shift: the plain unaligned load
// is as fast or faster, 128^3, double and float).
//
// In place, this stays exact: a slot is read and written by one cell only, and no load
// overlaps a store of the vector before (whose elements end just short of it), so no load
// waits on a store it cannot be forwarded from.
//
// The periodic wrap, at the row's two ends only: the first vector takes x = -1 from x = nx - 1
// (a broadcast, the lane prev() uses), the last one x = nx from x = 0; and of the stores, the
// first vector's lane 0 of a population moving to -x goes to x = nx - 1, the last vector's lane
// n - 1 of one moving to +x to x = 0 (single-lane masked stores). The last vector is the row's
// tail, 1..lanes cells, masked.
//
// line[i]: the line population i of cell x is read from (at x - c_ix in the odd step, x in the
// even one), aligned at x = 0. Population opposite(i) of the same cell is written back to the
// same element: the AA pattern's in-place property, so one pointer serves loads and stores.
template <int I, bool Shift, bool First, bool Last, class T>
[[gnu::always_inline]] inline simd::Vec<T> load_shifted(const T* p, int x, int n, int nx,
                                                        typename simd::Vec<T>::mask m) {
  using V = simd::Vec<T>;
  constexpr int s = Shift ? -c[I][0] : 0;
  if constexpr (s == 0) {
    if constexpr (Last) return V::loadu(m, p + x);
    else return V::load(p + x);
  } else if constexpr (s > 0) {
    // Cells x .. x + n - 1 read elements x + 1 .. x + n; past the row's end that is x = 0
    // (whose slot only the last cell writes, at the end of this vector).
    if constexpr (Last) return V::blend(simd::lane<T>(n - 1), V::loadu(simd::first_lanes<T>(n - 1), p + x + 1), V(p[0]));
    else return V::loadu(p + x + 1);
  } else {
    // Elements x - 1 .. x + n - 2; before the row's start that is x = nx - 1.
    if constexpr (First) return V::prev(V(p[nx - 1]), Last ? V::loadu(m, p) : V::load(p));
    else if constexpr (Last) return V::loadu(m, p + x - 1);
    else return V::loadu(p + x - 1);
  }
}
// Population I of the cells x .. x + n - 1 to line[opposite(I)], shifted by c_Ix in the odd step.
template <int I, bool Shift, bool First, bool Last, class T>
[[gnu::always_inline]] inline void store_shifted(const simd::Vec<T>& h, T* q, int x, int n, int nx,
                                                 typename simd::Vec<T>::mask m) {
  constexpr int s = Shift ? c[I][0] : 0;
  using M = typename simd::Vec<T>::mask;
  if constexpr (s > 0 && Last) {
    const M last = simd::lane<T>(n - 1);
    h.storeu(static_cast<M>(m & ~last), q + x + 1);
    h.storeu(last, q - (n - 1));  // lane n - 1 alone, at x = 0
  } else if constexpr (s < 0 && First) {
    const M full = Last ? m : static_cast<M>(~M(0));
    h.storeu(static_cast<M>(full & ~M(1)), q + x - 1);
    h.storeu(M(1), q + nx - 1);  // lane 0 alone, at x = nx - 1
  } else if constexpr (Last) {
    h.storeu(m, q + x + s);
  } else {
    h.storeu(q + x + s);
  }
}

// Measured at 128^3, 2 threads, best of three (MLUPS, forced double / float): none 197 / 353,
// 8 lines 215 / 408, 12 lines 216 / 405, 16 lines 213 / 385.
constexpr int prefetch_lines = 8;

// One vector of cells x .. x + n - 1 (n = lanes unless Last).
template <class T, bool Shift, bool First, bool Last, Forcing Fm, bool HasForce, bool Keep, int... I>
[[gnu::always_inline]] inline void relax_vector(int x, int n, int nx, T* const* line, const T* Fx, const T* Fy,
                                                const T* Fz, const Rates<simd::Vec<T>>& rv, T* U, std::size_t pitch,
                                                std::integer_sequence<int, I...>) {
  using V = simd::Vec<T>;
  constexpr int L = V::lanes;
  const auto m = Last ? simd::first_lanes<T>(n) : static_cast<typename V::mask>(~typename V::mask(0));
  if constexpr (!Last) {
    // Software prefetch, prefetch_lines ahead in every stream: the collision's few hundred
    // instructions per vector fill the core's window, so its loads would otherwise start late.
    // (Past the row's end it fetches the start of the next row, this thread's next.)
    (_mm_prefetch(reinterpret_cast<const char*>(line[I] + x + prefetch_lines * L), _MM_HINT_T0), ...);
    if constexpr (HasForce) {
      _mm_prefetch(reinterpret_cast<const char*>(Fx + x + prefetch_lines * L), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(Fy + x + prefetch_lines * L), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(Fz + x + prefetch_lines * L), _MM_HINT_T0);
    }
  }
  V h[Q] = {load_shifted<I, Shift, First, Last, T>(line[I], x, n, nx, m)...};
  V fx(T(0)), fy(T(0)), fz(T(0));
  if constexpr (HasForce) {
    fx = Last ? V::loadu(m, Fx + x) : V::loadu(Fx + x);
    fy = Last ? V::loadu(m, Fy + x) : V::loadu(Fy + x);
    fz = Last ? V::loadu(m, Fz + x) : V::loadu(Fz + x);
  }
  const auto u = collide<V, Fm, HasForce>(h, fx, fy, fz, rv);
  if constexpr (Keep) {
    u.x.storeu(m, U + x);
    u.y.storeu(m, U + pitch + x);
    u.z.storeu(m, U + 2 * pitch + x);
  }
  (store_shifted<I, Shift, First, Last, T>(h[I], line[opposite(I)], x, n, nx, m), ...);
}

// The row's first and last vectors, once per row: out of line, so the row's code stays one copy
// of the collision (compile time, and the loop's own code).
template <class T, bool Shift, bool First, bool Last, Forcing Fm, bool HasForce, bool Keep, int... I>
[[gnu::noinline]] void relax_edge_vector(int x, int n, int nx, T* const* line, const T* Fx, const T* Fy, const T* Fz,
                                         const Rates<simd::Vec<T>>& rv, T* U, std::size_t pitch,
                                         std::integer_sequence<int, I...> dirs) {
  relax_vector<T, Shift, First, Last, Fm, HasForce, Keep>(x, n, nx, line, Fx, Fy, Fz, rv, U, pitch, dirs);
}

template <class T, bool Shift, Forcing Fm, bool HasForce, bool Keep, int... I>
void relax_row_lines(int nx, T* const* line, const T* Fx, const T* Fy, const T* Fz, const Rates<T>& r, T* U,
                     std::size_t pitch, std::integer_sequence<int, I...> dirs) {
  using V = simd::Vec<T>;
  constexpr int L = V::lanes;
  const Rates<V> rv{r.omega_plus, r.omega_minus, r.src_plus, r.src_minus, r.half_omega_plus, r.half_omega_minus};
  if (nx <= L) {
    relax_edge_vector<T, Shift, true, true, Fm, HasForce, Keep>(0, nx, nx, line, Fx, Fy, Fz, rv, U, pitch, dirs);
    return;
  }
  // In the odd step the first vector goes last: it reads x = nx - 1, whose line at the row's
  // start lies beyond the prefetch (in a long row), a cache miss per stream and row (measured,
  // 128^3 double: the odd step 255 -> 290 MLUPS, where it had been 10% behind the ghost-cell
  // layout's; float, whose 128-cell row is 8 lines, 2% slower either way). The first vector's
  // elements are its own (each slot has one cell), so the order does not change the result.
  // The even step has no wrap: plain order.
  if constexpr (!Shift) relax_edge_vector<T, Shift, true, false, Fm, HasForce, Keep>(0, L, nx, line, Fx, Fy, Fz, rv, U, pitch, dirs);
  int x = L;
  for (; x + L < nx; x += L)
    relax_vector<T, Shift, false, false, Fm, HasForce, Keep>(x, L, nx, line, Fx, Fy, Fz, rv, U, pitch, dirs);
  relax_edge_vector<T, Shift, false, true, Fm, HasForce, Keep>(x, nx - x, nx, line, Fx, Fy, Fz, rv, U, pitch, dirs);
  if constexpr (Shift) relax_edge_vector<T, Shift, true, false, Fm, HasForce, Keep>(0, L, nx, line, Fx, Fy, Fz, rv, U, pitch, dirs);
}
#endif

template <class T, bool Odd, Forcing Fm, bool HasForce>
void sweep_impl(const SweepArgs<T>& a) {
  const int nx = a.nx, ny = a.ny, nz = a.nz;
  const int rows = ny * nz;
  T* const base = a.f;
  const std::size_t stride = a.stride;
  // Offset of cell x = 0 of row (y, z).
  const std::size_t pitch = a.pitch;
  auto row_of = [ny, pitch](int yy, int zz) {
    return pitch * (static_cast<std::size_t>(yy) + static_cast<std::size_t>(ny) * zz);
  };
  auto arr = [base, stride](int i) { return base + static_cast<std::size_t>(i) * stride; };

  // Offsets of the odd step's neighbour rows from this row, for rows away from the y walls and
  // the z wrap (most rows): there the pointer set-up is 19 additions.
  std::ptrdiff_t row_step[Q];
  for (int i = 0; i < Q; ++i)
    row_step[i] = static_cast<std::ptrdiff_t>(pitch) * (c[i][1] + static_cast<std::ptrdiff_t>(ny) * c[i][2]);

  auto relax_one_row = [&](int row) {
    const int y = row % ny, z = row / ny;
    const std::size_t here = row_of(y, z);
    const T* src[Q];
    T* dst[Q];
    T add_src[Q] = {}, add_dst[Q] = {};  // Ladd's terms, set in wall rows (zero elsewhere)
    int sx[Q], dx[Q];  // the x shift in src[i] and dst[i] (0 where a wall bounce stays put)
    bool wall_row = false;
    const bool plain = y > 0 && y < ny - 1 && z > 0 && z < nz - 1;
    if (!Odd || plain) {
#pragma GCC unroll 19
      for (int i = 0; i < Q; ++i) {
        if constexpr (Odd) {
          sx[i] = -c[i][0];
          dx[i] = c[i][0];
          src[i] = arr(opposite(i)) + here - row_step[i] - c[i][0];
          dst[i] = arr(i) + here + row_step[i] + c[i][0];
        } else {
          // Even step: own slots in, opposite slots out.
          sx[i] = dx[i] = 0;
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
          sx[i] = 0;
          src[i] = arr(i) + here;
          add_src[i] = T(6.0 * w[i] * cx * uw);
          wall_row = true;
        } else {
          sx[i] = -cx;
          src[i] = arr(opposite(i)) + row_of(wrap(ys, ny), wrap(z - cz, nz)) - cx;
        }
        // Post-collision population i goes to x + c_i, slot i, or bounces back into this
        // cell's opposite slot.
        const int yd = y + cy;
        if (a.walls && (yd < 0 || yd >= ny)) {
          const double uw = yd < 0 ? -a.wall_speed : a.wall_speed;
          dx[i] = 0;
          dst[i] = arr(opposite(i)) + here;
          add_dst[i] = T(-6.0 * w[i] * cx * uw);
          wall_row = true;
        } else {
          dx[i] = cx;
          dst[i] = arr(i) + row_of(wrap(yd, ny), wrap(z + cz, nz)) + cx;
        }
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
      return;
    }
#endif
    auto relax = [&](int x0, int x1, const T* const* s, T* const* d) {
      if (HasForce && slot < 0) {
        if (wall_row)
          relax_row<T, Fm, false, true>(x0, x1, s, d, add_src, add_dst, nullptr, nullptr, nullptr, a.rates);
        else
          relax_row<T, Fm, false, false>(x0, x1, s, d, add_src, add_dst, nullptr, nullptr, nullptr, a.rates);
      } else if (U) {
        if (wall_row)
          relax_row<T, Fm, HasForce, true, true>(x0, x1, s, d, add_src, add_dst, Fx, Fy, Fz, a.rates, U, pitch);
        else
          relax_row<T, Fm, HasForce, false, true>(x0, x1, s, d, add_src, add_dst, Fx, Fy, Fz, a.rates, U, pitch);
      } else if (wall_row) {
        relax_row<T, Fm, HasForce, true>(x0, x1, s, d, add_src, add_dst, Fx, Fy, Fz, a.rates);
      } else {
        relax_row<T, Fm, HasForce, false>(x0, x1, s, d, add_src, add_dst, Fx, Fy, Fz, a.rates);
      }
    };
    if constexpr (!Odd) {
      relax(0, nx, src, dst);
    } else {
      // The cells between the ends need no wrap; each end cell gets pointers whose x shift is
      // taken modulo nx.
      if (nx > 2) relax(1, nx - 1, src, dst);
      for (int e : {0, nx - 1}) {
        const T* se[Q];
        T* de[Q];
        for (int i = 0; i < Q; ++i) {
          se[i] = src[i] + (wrap(e + sx[i], nx) - (e + sx[i]));
          de[i] = dst[i] + (wrap(e + dx[i], nx) - (e + dx[i]));
        }
        relax(e, e + 1, se, de);
        if (nx == 1) break;
      }
    }
  };
  // The part's rows: a row is forced when there is a force field and row_slot (if any) gives it
  // a slot.
  auto in_part = [&](int row) {
    if (a.part == RowPart::all) return true;
    const bool forced = a.force && (!a.row_slot || a.row_slot[row] >= 0);
    return forced == (a.part == RowPart::forced);
  };
  if (!a.planes) {
#pragma omp parallel for schedule(static) num_threads(a.threads)
    for (int row = 0; row < rows; ++row)
      if (in_part(row)) relax_one_row(row);
    return;
  }
  // Shared with the enclosing region's threads, a z-plane at a time.
  for (int z = a.planes->next(a.me); z >= 0; z = a.planes->next(a.me))
    for (int row = z * ny; row < (z + 1) * ny; ++row)
      if (in_part(row)) relax_one_row(row);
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
