// The AA-pattern sweep, compiled twice (CMake: -march=x86-64-v3 into namespace sweep_avx2,
// -march=x86-64-v4 with 512-bit vectors into sweep_avx512). The collision is compute-heavy
// enough (about 250 flops per cell) that vector width decides whether the step reaches the
// memory roofline, so both builds exist and sweep_dispatch.cpp picks one at run time.
#include <omp.h>

#include <algorithm>

#include "lattice/collide.hpp"
#include "lattice/d3q19.hpp"
#include "lattice/sweep.hpp"

#ifndef RBCX_SWEEP_NS
#error "RBCX_SWEEP_NS must name the namespace of this build of the kernel"
#endif

namespace rbcx::lattice::RBCX_SWEEP_NS {

using namespace d3q19;

namespace {

inline int wrap(int a, int n) { return a < 0 ? a + n : (a >= n ? a - n : a); }

// The x-periodic edge cells (x = 0 and nx - 1) of many rows, collected and relaxed together
// so that they too go through the vectorised collision. Deferring them is safe: in the AA
// pattern a cell reads and writes only its own 19 elements, which no other cell touches.
template <class T, Forcing Fm, bool HasForce>
class EdgeBatch {
 public:
  explicit EdgeBatch(const Rates<T>& r) : r_(r) {}

  void add(int x, int nx, const T* const* src, const int* sx, T* const* dst, const int* dx, const T* add_src,
           const T* add_dst, const T* Fx, const T* Fy, const T* Fz) {
    for (int i = 0; i < Q; ++i) {
      in_[n_][i] = src[i] + wrap(x + sx[i], nx);
      out_[n_][i] = dst[i] + wrap(x + dx[i], nx);
      add_in_[n_][i] = add_src[i];
      add_out_[n_][i] = add_dst[i];
    }
    if constexpr (HasForce) {
      f_[0][n_] = Fx[x];
      f_[1][n_] = Fy[x];
      f_[2][n_] = Fz[x];
    }
    if (++n_ == B) flush();
  }

  static constexpr int width = 64 / int(sizeof(T));  // cells relaxed together: one 512-bit vector

  void flush() {
    if (n_ == 0) return;
    alignas(64) T buf[Q][B] = {};  // a short last batch relaxes rest-state lanes, never stored
    for (int k = 0; k < n_; ++k)
      for (int i = 0; i < Q; ++i) buf[i][k] = *in_[k][i] + add_in_[k][i];
    for (int k = n_; k < B; ++k)
      f_[0][k] = f_[1][k] = f_[2][k] = T(0);
#pragma GCC ivdep
    for (int k = 0; k < B; ++k) {
      T h[Q];
#pragma GCC unroll 19
      for (int i = 0; i < Q; ++i) h[i] = buf[i][k];
      collide<T, Fm, HasForce>(h, f_[0][k], f_[1][k], f_[2][k], r_);
#pragma GCC unroll 19
      for (int i = 0; i < Q; ++i) buf[i][k] = h[i];
    }
    for (int k = 0; k < n_; ++k)
      for (int i = 0; i < Q; ++i) *out_[k][i] = buf[i][k] + add_out_[k][i];
    n_ = 0;
  }

 private:
  static constexpr int B = width;
  Rates<T> r_;
  int n_ = 0;
  const T* in_[B][Q];
  T* out_[B][Q];
  T add_in_[B][Q], add_out_[B][Q];
  alignas(64) T f_[3][B] = {};
};

// Loads, relaxes and stores cells x_begin <= x < x_end of one x-row, none of them at an x edge. src/dst hold, per
// direction, the row pointer the value comes from / goes to and an x shift; add_src/add_dst
// carry Ladd's wall term (zero off walls).
template <class T, Forcing Fm, bool HasForce, bool Wall>
void row_interior(int x_begin, int x_end, const T* const* src, const int* sx, T* const* dst, const int* dx, const T* add_src,
                  const T* add_dst, const T* Fx, const T* Fy, const T* Fz, const Rates<T>& r) {
  // Every direction is a contiguous run at a constant offset. Each cell reads and writes its
  // own 19 elements only (the AA pattern's point), so iterations are independent.
  const T* sp[Q];
  T* dp[Q];
  for (int i = 0; i < Q; ++i) {
    sp[i] = src[i] + sx[i];
    dp[i] = dst[i] + dx[i];
  }
#pragma GCC ivdep
  for (int x = x_begin; x < x_end; ++x) {
    T h[Q];
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) h[i] = Wall ? sp[i][x] + add_src[i] : sp[i][x];
    T fx = T(0), fy = T(0), fz = T(0);
    if constexpr (HasForce) {
      fx = Fx[x];
      fy = Fy[x];
      fz = Fz[x];
    }
    collide<T, Fm, HasForce>(h, fx, fy, fz, r);
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) dp[i][x] = Wall ? h[i] + add_dst[i] : h[i];
  }
}

template <class T, bool Odd, Forcing Fm, bool HasForce>
void sweep_impl(const SweepArgs<T>& a) {
  const int nx = a.nx, ny = a.ny, nz = a.nz;
  const int rows = ny * nz;
  T* const base = a.f;
  const std::size_t stride = a.stride;

#pragma omp parallel num_threads(a.threads)
  {
  EdgeBatch<T, Fm, HasForce> edges(a.rates);
#pragma omp for schedule(static) nowait
  for (int row = 0; row < rows; ++row) {
    const int y = row % ny, z = row / ny;
    auto row_of = [&](int yy, int zz) {
      return static_cast<std::size_t>(nx) * (static_cast<std::size_t>(yy) + static_cast<std::size_t>(ny) * zz);
    };
    auto arr = [&](int i) { return base + static_cast<std::size_t>(i) * stride; };
    const std::size_t here = row_of(y, z);
    const T* src[Q];
    T* dst[Q];
    int sx[Q], dx[Q];
    T add_src[Q], add_dst[Q];
    bool wall_row = false;
    for (int i = 0; i < Q; ++i) {
      add_src[i] = add_dst[i] = T(0);
      if constexpr (!Odd) {
        // Even step: own slots in, opposite slots out.
        src[i] = arr(i) + here;
        dst[i] = arr(opposite(i)) + here;
        sx[i] = dx[i] = 0;
        continue;
      }
      const int cx = c[i][0], cy = c[i][1], cz = c[i][2];
      // Population i arriving here left (x - c_i) in its opposite slot, or bounced off a wall.
      const int ys = y - cy;
      if (a.walls && (ys < 0 || ys >= ny)) {
        const double uw = ys < 0 ? -a.wall_speed : a.wall_speed;
        src[i] = arr(i) + here;
        sx[i] = 0;
        add_src[i] = T(6.0 * w[i] * cx * uw);
        wall_row = true;
      } else {
        src[i] = arr(opposite(i)) + row_of(wrap(ys, ny), wrap(z - cz, nz));
        sx[i] = -cx;
      }
      // Post-collision population i goes to (x + c_i), slot i, or bounces back into this
      // cell's opposite slot.
      const int yd = y + cy;
      if (a.walls && (yd < 0 || yd >= ny)) {
        const double uw = yd < 0 ? -a.wall_speed : a.wall_speed;
        dst[i] = arr(opposite(i)) + here;
        dx[i] = 0;
        add_dst[i] = T(-6.0 * w[i] * cx * uw);
        wall_row = true;
      } else {
        dst[i] = arr(i) + row_of(wrap(yd, ny), wrap(z + cz, nz));
        dx[i] = cx;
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
    // The AVX-512 build runs the whole interior with masked vectors (its tail is one masked
    // vector); the AVX2 build, which has no masked tail, stops at a multiple of the batch width
    // so it never falls into a scalar remainder. Edges and leftovers go to the batch.
#ifdef RBCX_MASKED_TAIL
    const int body_end = nx > 1 ? nx - 1 : 1;
#else
    const int body_end = 1 + std::max(0, nx - 2) / edges.width * edges.width;
#endif
    if (wall_row)
      row_interior<T, Fm, HasForce, true>(1, body_end, src, sx, dst, dx, add_src, add_dst, Fx, Fy, Fz, a.rates);
    else
      row_interior<T, Fm, HasForce, false>(1, body_end, src, sx, dst, dx, add_src, add_dst, Fx, Fy, Fz, a.rates);
    edges.add(0, nx, src, sx, dst, dx, add_src, add_dst, Fx, Fy, Fz);
    for (int x = body_end; x < nx; ++x) edges.add(x, nx, src, sx, dst, dx, add_src, add_dst, Fx, Fy, Fz);
  }
  edges.flush();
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
