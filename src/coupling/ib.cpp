#include "coupling/ib.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rbcx::coupling {

namespace {
inline int wrap(int a, int n) {
  a %= n;
  return a < 0 ? a + n : a;
}

inline Stencil3 stencil3(Kernel k, const Points& X, Eigen::Index i) {
  return {{stencil(k, X(0, i)), stencil(k, X(1, i)), stencil(k, X(2, i))}};
}
}  // namespace

template <class T>
void Spreader<T>::spread(const Points& X, const Points& F, lattice::Lattice<T>& lat) {
  const lattice::Params& p = lat.params();
  T* fx = lat.force(0);
  T* fy = lat.force(1);
  T* fz = lat.force(2);
  auto cell_y = [&](int y) { return p.walls ? y : wrap(y, p.ny); };
  // Clear the block the last call wrote, row by row: one contiguous run of x per row unless
  // the block crosses the x boundary.
  const bool block_inside_x = lo_[0] >= 0 && hi_[0] < p.nx;
  for (int z = lo_[2]; z <= hi_[2]; ++z)
    for (int y = lo_[1]; y <= hi_[1]; ++y) {
      const int yy = cell_y(y);
      if (yy < 0 || yy >= p.ny) continue;
      const std::size_t row = lat.index(0, yy, wrap(z, p.nz));
      if (block_inside_x) {
        const std::size_t len = static_cast<std::size_t>(hi_[0] - lo_[0] + 1);
        std::fill_n(fx + row + lo_[0], len, T(0));
        std::fill_n(fy + row + lo_[0], len, T(0));
        std::fill_n(fz + row + lo_[0], len, T(0));
      } else {
        for (int x = lo_[0]; x <= hi_[0]; ++x) {
          const std::size_t cell = row + static_cast<std::size_t>(wrap(x, p.nx));
          fx[cell] = fy[cell] = fz[cell] = T(0);
        }
      }
    }
  const Eigen::Index nodes = X.cols();
  if (nodes == 0) {
    hi_[0] = hi_[1] = hi_[2] = -1;
    lat.set_force_rows(0, -1, 0, -1);  // no force anywhere
    return;
  }
  const int n = width(kernel_);
  // Members, not locals: a fresh allocation of this size each step is a fresh mmap whose pages
  // the kernel zeroes (measured: 7% of a level-4 step).
  std::vector<Stencil3>& st = st_;
  st.resize(static_cast<std::size_t>(nodes));
  // 12 kernel evaluations per node, square roots among them: worth both threads.
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < nodes; ++i) st[i] = stencil3(kernel_, X, i);
  // The block from the nodes' bounding box: the first node of a stencil is monotone in s.
  const Eigen::Vector3d xlo = X.rowwise().minCoeff(), xhi = X.rowwise().maxCoeff();
  for (int a = 0; a < 3; ++a) {
    lo_[a] = stencil_first(kernel_, xlo[a]);
    hi_[a] = stencil_first(kernel_, xhi[a]) + n - 1;
  }
  // Nodes sorted by the first plane of their stencil (a stable counting sort): a plane then
  // visits only the nodes of the n buckets that reach it, not every node.
  const int z0 = lo_[2], planes = hi_[2] - lo_[2] + 1;
  std::vector<int>& start = plane_start_;
  std::vector<int>& by_plane = by_plane_;
  start.assign(static_cast<std::size_t>(planes) + 1, 0);
  for (const Stencil3& s3 : st) ++start[static_cast<std::size_t>(s3.s[2].i0 - z0) + 1];
  for (int q = 0; q < planes; ++q) start[q + 1] += start[q];
  by_plane.resize(static_cast<std::size_t>(nodes));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (Eigen::Index i = 0; i < nodes; ++i) by_plane[fill[st[i].s[2].i0 - z0]++] = static_cast<int>(i);
  }
  // Each unwrapped z-plane of the block sums the nodes that reach it, bucket by bucket in node
  // order: one thread per plane, so the sums are the same for any thread count. (A block deeper
  // than the box would map two planes onto one cell: then one thread does all.)
#pragma omp parallel for schedule(static) if (planes <= p.nz)
  for (int zp = 0; zp < planes; ++zp) {
    const int z = wrap(z0 + zp, p.nz);
    for (int c = n - 1; c >= 0; --c) {
      const int q = zp - c;  // bucket whose stencils reach this plane at their c-th plane
      if (q < 0 || q >= planes) continue;
      for (int k = start[q]; k < start[q + 1]; ++k) {
        const int i = by_plane[k];
        const Stencil3& s3 = st[i];
        const double wz = s3.s[2].w[c];
        const double f0 = F(0, i) * wz, f1 = F(1, i) * wz, f2 = F(2, i) * wz;
        const int x0 = s3.s[0].i0;
        const bool no_wrap = x0 >= 0 && x0 + n <= p.nx;  // all but stencils across the x boundary
        for (int b = 0; b < n; ++b) {
          const int y = cell_y(s3.s[1].i0 + b);
          if (y < 0 || y >= p.ny) continue;
          const double wy = s3.s[1].w[b];
          const double g0 = f0 * wy, g1 = f1 * wy, g2 = f2 * wy;
          const std::size_t row = lat.index(0, y, z);
          for (int a = 0; a < n; ++a) {
            const double wx = s3.s[0].w[a];
            const std::size_t cell = row + static_cast<std::size_t>(no_wrap ? x0 + a : wrap(x0 + a, p.nx));
            fx[cell] += T(wx * g0);
            fy[cell] += T(wx * g1);
            fz[cell] += T(wx * g2);
          }
        }
      }
    }
  }
  // Outside the block the force is zero: those rows take the lattice's unforced update.
  lat.set_force_rows(lo_[1], hi_[1], lo_[2], hi_[2]);
}

// The reference version, straight from the populations at every stencil point: the coupled
// step uses interpolate_kept, tests compare the two.
template <class T>
void interpolate(const lattice::Lattice<T>& lat, const Points& X, Kernel k, Points& U) {
  const lattice::Params& p = lat.params();
  const int n = width(k);
  U.resize(3, X.cols());
#pragma omp parallel for schedule(static)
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

template <class T>
void interpolate_kept(const lattice::Lattice<T>& lat, const Spreader<T>& sp, Points& U) {
  const lattice::Params& p = lat.params();
  const std::vector<Stencil3>& st = sp.stencils();
  const Eigen::Index nodes = static_cast<Eigen::Index>(st.size());
  U.resize(3, nodes);
  const int n = width(sp.kernel());
  const std::size_t pitch = lat.row_pitch();
  bool missing = false;
  // Per node: its n x n stencil rows, each read at n consecutive x (wrapped at the boundary).
#pragma omp parallel for schedule(static) reduction(|| : missing)
  for (Eigen::Index i = 0; i < nodes; ++i) {
    const Stencil3& s3 = st[static_cast<std::size_t>(i)];
    const int x0 = s3.s[0].i0;
    const bool no_wrap = x0 >= 0 && x0 + n <= p.nx;
    double sum[3] = {0, 0, 0};
    for (int c = 0; c < n; ++c) {
      const int z = wrap(s3.s[2].i0 + c, p.nz);
      for (int b = 0; b < n; ++b) {
        int y = s3.s[1].i0 + b;
        if (p.walls && (y < 0 || y >= p.ny)) continue;  // beyond a wall: dropped, as in spreading
        y = wrap(y, p.ny);
        const T* row = lat.kept_velocity_row(y, z);
        if (!row) {
          missing = true;
          continue;
        }
        const double wyz = s3.s[1].w[b] * s3.s[2].w[c];
        for (int a = 0; a < n; ++a) {
          const std::size_t x = static_cast<std::size_t>(no_wrap ? x0 + a : wrap(x0 + a, p.nx));
          const double wt = s3.s[0].w[a] * wyz;
          sum[0] += wt * static_cast<double>(row[x]);
          sum[1] += wt * static_cast<double>(row[pitch + x]);
          sum[2] += wt * static_cast<double>(row[2 * pitch + x]);
        }
      }
    }
    U(0, i) = sum[0];
    U(1, i) = sum[1];
    U(2, i) = sum[2];
  }
  if (missing)
    throw std::logic_error("interpolate_kept: a stencil reaches a row the last step kept no velocity for");
}

template class Spreader<double>;
template class Spreader<float>;
template void interpolate<double>(const lattice::Lattice<double>&, const Points&, Kernel, Points&);
template void interpolate<float>(const lattice::Lattice<float>&, const Points&, Kernel, Points&);
template void interpolate_kept<double>(const lattice::Lattice<double>&, const Spreader<double>&, Points&);
template void interpolate_kept<float>(const lattice::Lattice<float>&, const Spreader<float>&, Points&);

}  // namespace rbcx::coupling
