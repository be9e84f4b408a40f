#include "coupling/ib.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace rbcx::coupling {

namespace {
inline int wrap(int a, int n) {
  a %= n;
  return a < 0 ? a + n : a;
}

inline Stencil3 stencil3(Kernel k, const Points& X, Eigen::Index i) {
  return {{stencil(k, X(0, i)), stencil(k, X(1, i)), stencil(k, X(2, i))}};
}

using v4d = double __attribute__((vector_size(32)));
using v4f = float __attribute__((vector_size(16)));

// The 4-point stencils of one node on all three axes at once: delta.hpp's closed form with the
// three floors and square roots as one vector each (spreading computes these on one thread,
// where they and the packing were about 40% of its time at level 3). Equal to stencil() to rounding (tested).
inline Stencil3 stencil3_four_point(const double* x) {
  const v4d s = {x[0], x[1], x[2], 0.0};
#ifdef __AVX__
  const v4d f = __builtin_ia32_roundpd256(s, 0x9);  // floor, no precision exception
  const v4d t = s - f;
  const v4d q = __builtin_ia32_sqrtpd256(1.0 + 4.0 * t - 4.0 * t * t);
#else  // RBCX_ARCH empty: the same lane by lane
  const v4d f = {std::floor(s[0]), std::floor(s[1]), std::floor(s[2]), 0.0};
  const v4d t = s - f;
  const v4d r = 1.0 + 4.0 * t - 4.0 * t * t;
  const v4d q = {std::sqrt(r[0]), std::sqrt(r[1]), std::sqrt(r[2]), 1.0};
#endif
  Stencil3 r;
  for (int a = 0; a < 3; ++a) {
    r.s[a].i0 = static_cast<int>(f[a]) - 1;
    const v4d base = v4d{3.0, 3.0, 1.0, 1.0} + v4d{-2.0, -2.0, 2.0, 2.0} * t[a];
    const v4d w = 0.125 * (base + v4d{-1.0, 1.0, 1.0, -1.0} * q[a]);
    std::memcpy(r.s[a].w, &w, sizeof w);
  }
  return r;
}

// p[0..3] as a vector of doubles.
template <class T>
inline v4d row4(const T* p) {
  if constexpr (std::is_same_v<T, double>) {
    v4d v;
    std::memcpy(&v, p, sizeof v);
    return v;
  } else {
    v4f v;
    std::memcpy(&v, p, sizeof v);
    return __builtin_convertvector(v, v4d);
  }
}

// p[0..3] += w[0..3] g as one vector (GCC's vectoriser does not find it in the plane loop's
// control flow); the weights in double, the sum in the field's precision.
template <class T>
inline void add_row4(T* p, const double* w, double g) {
  v4d wv;
  std::memcpy(&wv, w, sizeof wv);
  const v4d add = wv * g;
  if constexpr (std::is_same_v<T, double>) {
    v4d pv;
    std::memcpy(&pv, p, sizeof pv);
    pv += add;
    std::memcpy(p, &pv, sizeof pv);
  } else {
    v4f pv;
    std::memcpy(&pv, p, sizeof pv);
    pv += __builtin_convertvector(add, v4f);
    std::memcpy(p, &pv, sizeof pv);
  }
}

// Each z-plane of the box first clears what the last call wrote into it, then sums the nodes
// that reach it, bucket by bucket in node order: one thread per plane, so the sums are the same
// for any thread count, and a plane's lines stay in one core's cache from clearing to summing.
// Blocks are unwrapped ranges of planes; every plane of either block that falls on box plane z
// is done by z's thread, in ascending order (a block deeper than the box puts two on one z). N,
// the kernel's width, is a constant so the loops unroll; the nodes come packed in plane order,
// so a plane reads them in sequence.
template <int N, class T>
void spread_planes(const std::vector<SpreadNode>& nodes, const std::vector<int>& start, const Block& old_block,
                   const Block& block, lattice::Lattice<T>& lat) {
  const lattice::Params& p = lat.params();
  T* const fx = lat.force(0);
  T* const fy = lat.force(1);
  T* const fz = lat.force(2);
  const std::size_t row_y = lat.index(0, 1, 0) - lat.index(0, 0, 0);
  const int z0 = block.lo[2], planes = block.hi[2] - block.lo[2] + 1;
  const bool had_old = old_block.hi[2] >= old_block.lo[2];
  const int u0 = had_old ? std::min(z0, old_block.lo[2]) : z0;
  const int u1 = had_old ? std::max(block.hi[2], old_block.hi[2]) : block.hi[2];
  const int span = std::min(u1 - u0 + 1, p.nz);  // box planes touched, counted from u0
  const bool old_inside_x = old_block.lo[0] >= 0 && old_block.hi[0] < p.nx;
  // The first plane of [lo, hi] on box plane z (beyond hi if none).
  auto first_on = [&](int z, int lo) { return lo + wrap(z - lo, p.nz); };
  // Inside another parallel region (the coupled step's force thread): on this thread alone.
#pragma omp parallel for schedule(static) num_threads(lat.threads()) if (!omp_in_parallel())
  for (int j = 0; j < span; ++j) {
    const int z = wrap(u0 + j, p.nz);
    const std::size_t plane = lat.index(0, 0, z);
    for (int zu = had_old ? first_on(z, old_block.lo[2]) : 1; had_old && zu <= old_block.hi[2]; zu += p.nz) {
      for (int y = old_block.lo[1]; y <= old_block.hi[1]; ++y) {
        const int yy = p.walls ? y : wrap(y, p.ny);
        if (yy < 0 || yy >= p.ny) continue;
        const std::size_t row = plane + row_y * static_cast<std::size_t>(yy);
        if (old_inside_x) {
          const std::size_t len = static_cast<std::size_t>(old_block.hi[0] - old_block.lo[0] + 1);
          std::fill_n(fx + row + old_block.lo[0], len, T(0));
          std::fill_n(fy + row + old_block.lo[0], len, T(0));
          std::fill_n(fz + row + old_block.lo[0], len, T(0));
        } else {
          for (int x = old_block.lo[0]; x <= old_block.hi[0]; ++x) {
            const std::size_t cell = row + static_cast<std::size_t>(wrap(x, p.nx));
            fx[cell] = fy[cell] = fz[cell] = T(0);
          }
        }
      }
    }
    for (int zp = planes > 0 ? first_on(z, z0) - z0 : 0; zp < planes; zp += p.nz) {
      for (int c = N - 1; c >= 0; --c) {
        const int q = zp - c;  // bucket whose stencils reach this plane at their c-th plane
        if (q < 0 || q >= planes) continue;
        for (int k = start[q]; k < start[q + 1]; ++k) {
          const SpreadNode& nd = nodes[static_cast<std::size_t>(k)];
          const Stencil3& s3 = nd.s;
          const double wz = s3.s[2].w[c];
          const double f0 = nd.f[0] * wz, f1 = nd.f[1] * wz, f2 = nd.f[2] * wz;
          const int x0 = s3.s[0].i0;
          const bool no_wrap = x0 >= 0 && x0 + N <= p.nx;  // all but stencils across the x boundary
          for (int b = 0; b < N; ++b) {
            int y = s3.s[1].i0 + b;
            if (p.walls) {
              if (y < 0 || y >= p.ny) continue;  // beyond a wall: dropped
            } else {
              y = wrap(y, p.ny);
            }
            const double wy = s3.s[1].w[b];
            const double g0 = f0 * wy, g1 = f1 * wy, g2 = f2 * wy;
            const std::size_t row = plane + row_y * static_cast<std::size_t>(y);
            if (no_wrap) {
              // N consecutive cells: with the 4-point kernel one short vector per component.
              const double* wx = s3.s[0].w;
              if constexpr (N == 4) {
                add_row4(fx + row + x0, wx, g0);
                add_row4(fy + row + x0, wx, g1);
                add_row4(fz + row + x0, wx, g2);
              } else {
                for (int a = 0; a < N; ++a) {
                  fx[row + x0 + a] += T(wx[a] * g0);
                  fy[row + x0 + a] += T(wx[a] * g1);
                  fz[row + x0 + a] += T(wx[a] * g2);
                }
              }
            } else {
              for (int a = 0; a < N; ++a) {
                const double wx = s3.s[0].w[a];
                const std::size_t cell = row + static_cast<std::size_t>(wrap(x0 + a, p.nx));
                fx[cell] += T(wx * g0);
                fy[cell] += T(wx * g1);
                fz[cell] += T(wx * g2);
              }
            }
          }
        }
      }
    }
  }
}
}  // namespace

template <class T>
void Spreader<T>::spread(const Points& X, const Points& F, lattice::Lattice<T>& lat) {
  plan_rows(X, lat);
  spread_planned(X, F, lat);
}

template <class T>
void Spreader<T>::plan_rows(const Points& X, lattice::Lattice<T>& lat) {
  old_block_ = block_;
  const Eigen::Index count = X.cols();
  const int n = width(kernel_);
  if (count == 0) {
    block_ = Block{};
  } else {
    // The block from the nodes' bounding box: the first node of a stencil is monotone in s.
    const Eigen::Vector3d xlo = X.rowwise().minCoeff(), xhi = X.rowwise().maxCoeff();
    for (int a = 0; a < 3; ++a) {
      block_.lo[a] = stencil_first(kernel_, xlo[a]);
      block_.hi[a] = stencil_first(kernel_, xhi[a]) + n - 1;
    }
  }
  // Outside the block the force is zero: those rows take the lattice's unforced update.
  if (count == 0) lat.set_force_rows(0, -1, 0, -1);
  else lat.set_force_rows(block_.lo[1], block_.hi[1], block_.lo[2], block_.hi[2]);
}

template <class T>
void Spreader<T>::spread_planned(const Points& X, const Points& F, lattice::Lattice<T>& lat) {
  const Block old_block = old_block_;
  const Eigen::Index count = X.cols();
  const int n = width(kernel_);
  // Nodes sorted by the first plane of their stencil (a stable counting sort), each stencil
  // computed straight into its place beside the node's force: a plane then reads only the n
  // buckets that reach it, in sequence. On one thread: in parallel the 12 kernel evaluations
  // per node saved less than the planes' threads then lost reading what the other core wrote
  // (measured at level 3). The buffers are members, not locals: a fresh allocation of this size
  // each step is a fresh mmap whose pages the kernel zeroes (measured: 7% of a level-4 step).
  const int z0 = block_.lo[2], planes = block_.hi[2] - block_.lo[2] + 1;
  std::vector<int>& start = plane_start_;
  start.assign(static_cast<std::size_t>(std::max(planes, 0)) + 1, 0);
  first_plane_.resize(static_cast<std::size_t>(count));
  for (Eigen::Index i = 0; i < count; ++i) {
    const int q = stencil_first(kernel_, X(2, i)) - z0;
    first_plane_[static_cast<std::size_t>(i)] = q;
    ++start[static_cast<std::size_t>(q) + 1];
  }
  for (int q = 0; q < planes; ++q) start[q + 1] += start[q];
  packed_.resize(static_cast<std::size_t>(count));
  fill_.assign(start.begin(), start.end() - 1);
  for (Eigen::Index i = 0; i < count; ++i) {
    SpreadNode& nd = packed_[static_cast<std::size_t>(fill_[first_plane_[static_cast<std::size_t>(i)]]++)];
    nd.s = kernel_ == Kernel::four_point ? stencil3_four_point(&X(0, i)) : stencil3(kernel_, X, i);
    nd.f[0] = F(0, i);
    nd.f[1] = F(1, i);
    nd.f[2] = F(2, i);
    nd.node = static_cast<int>(i);
  }
  switch (n) {
    case 2: spread_planes<2, T>(packed_, start, old_block, block_, lat); break;
    case 3: spread_planes<3, T>(packed_, start, old_block, block_, lat); break;
    default: spread_planes<4, T>(packed_, start, old_block, block_, lat); break;
  }
}

// The reference version, straight from the populations at every stencil point: the coupled
// step uses interpolate_kept, tests compare the two.
template <class T>
void interpolate(const lattice::Lattice<T>& lat, const Points& X, Kernel k, Points& U) {
  const lattice::Params& p = lat.params();
  const int n = width(k);
  U.resize(3, X.cols());
#pragma omp parallel for schedule(static) num_threads(lat.threads())
  for (Eigen::Index i = 0; i < X.cols(); ++i) {
    const Stencil3 s3 = stencil3(k, X, i);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int c = 0; c < n; ++c) {
      const int z = wrap(s3.s[2].i0 + c, p.nz);
      for (int b = 0; b < n; ++b) {
        int y = s3.s[1].i0 + b;
        if (p.walls && (y < 0 || y >= p.ny)) continue;  // beyond a wall: dropped, as in spreading
        y = wrap(y, p.ny);
        const double wyz = s3.s[1].w[b] * s3.s[2].w[c];
        for (int a = 0; a < n; ++a) {
          const lattice::Macro m = lat.macro(wrap(s3.s[0].i0 + a, p.nx), y, z);
          sum += s3.s[0].w[a] * wyz * Eigen::Vector3d(m.u[0], m.u[1], m.u[2]);
        }
      }
    }
    U.col(i) = sum;
  }
}

namespace {
// Per node: its N x N stencil rows, each read at N consecutive x (wrapped at the boundary); N a
// constant, as in spreading. The nodes in plane order: a thread's nodes then lie mostly in the
// planes whose rows its own core relaxed in the lattice step (rows are split by z), so the
// kept velocity is read from the core that wrote it.
template <int N, class T>
bool interpolate_kept_n(const lattice::Lattice<T>& lat, const std::vector<SpreadNode>& nodes, Points& U) {
  const lattice::Params& p = lat.params();
  const Eigen::Index count = static_cast<Eigen::Index>(nodes.size());
  const std::size_t pitch = lat.row_pitch();
  bool missing = false;
#pragma omp parallel for schedule(static) num_threads(lat.threads()) reduction(|| : missing)
  for (Eigen::Index k = 0; k < count; ++k) {
    const SpreadNode& nd = nodes[static_cast<std::size_t>(k)];
    const Stencil3& s3 = nd.s;
    const Eigen::Index i = nd.node;
    const int x0 = s3.s[0].i0;
    const bool no_wrap = x0 >= 0 && x0 + N <= p.nx;
    std::size_t xs[N];
    for (int a = 0; a < N; ++a) xs[a] = static_cast<std::size_t>(no_wrap ? x0 + a : wrap(x0 + a, p.nx));
    double sum[3] = {0, 0, 0};
    v4d acc[3] = {v4d{}, v4d{}, v4d{}};  // lane a: cells x0 + a (4-point kernel, no x wrap)
    for (int c = 0; c < N; ++c) {
      const int z = wrap(s3.s[2].i0 + c, p.nz);
      for (int b = 0; b < N; ++b) {
        int y = s3.s[1].i0 + b;
        if (p.walls && (y < 0 || y >= p.ny)) continue;  // beyond a wall: dropped, as in spreading
        y = wrap(y, p.ny);
        const T* row = lat.kept_velocity_row(y, z);
        if (!row) {
          missing = true;
          continue;
        }
        const double wyz = s3.s[1].w[b] * s3.s[2].w[c];
        if constexpr (N == 4) {
          if (no_wrap) {
            // Four consecutive cells per component as one vector, summed lane-wise.
            acc[0] += wyz * row4(row + x0);
            acc[1] += wyz * row4(row + pitch + x0);
            acc[2] += wyz * row4(row + 2 * pitch + x0);
            continue;
          }
        }
        double r0 = 0, r1 = 0, r2 = 0;
        for (int a = 0; a < N; ++a) {
          const double wx = s3.s[0].w[a];
          r0 += wx * static_cast<double>(row[xs[a]]);
          r1 += wx * static_cast<double>(row[pitch + xs[a]]);
          r2 += wx * static_cast<double>(row[2 * pitch + xs[a]]);
        }
        sum[0] += wyz * r0;
        sum[1] += wyz * r1;
        sum[2] += wyz * r2;
      }
    }
    if constexpr (N == 4) {
      v4d wxv;
      std::memcpy(&wxv, s3.s[0].w, sizeof wxv);
      for (int d = 0; d < 3; ++d) {
        const v4d t = acc[d] * wxv;
        sum[d] += (t[0] + t[1]) + (t[2] + t[3]);
      }
    }
    U(0, i) = sum[0];
    U(1, i) = sum[1];
    U(2, i) = sum[2];
  }
  return !missing;
}
}  // namespace

template <class T>
void interpolate_kept(const lattice::Lattice<T>& lat, const Spreader<T>& sp, Points& U) {
  const std::vector<SpreadNode>& nodes = sp.packed();
  U.resize(3, static_cast<Eigen::Index>(nodes.size()));
  bool complete = false;
  switch (width(sp.kernel())) {
    case 2: complete = interpolate_kept_n<2, T>(lat, nodes, U); break;
    case 3: complete = interpolate_kept_n<3, T>(lat, nodes, U); break;
    default: complete = interpolate_kept_n<4, T>(lat, nodes, U); break;
  }
  if (!complete)
    throw std::logic_error("interpolate_kept: a stencil reaches a row the last step kept no velocity for");
}

template class Spreader<double>;
template class Spreader<float>;
template void interpolate<double>(const lattice::Lattice<double>&, const Points&, Kernel, Points&);
template void interpolate<float>(const lattice::Lattice<float>&, const Points&, Kernel, Points&);
template void interpolate_kept<double>(const lattice::Lattice<double>&, const Spreader<double>&, Points&);
template void interpolate_kept<float>(const lattice::Lattice<float>&, const Spreader<float>&, Points&);

}  // namespace rbcx::coupling
