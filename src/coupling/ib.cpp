#include "coupling/ib.hpp"

#include <algorithm>
#include <cmath>

namespace rbcx::coupling {

namespace {
inline int wrap(int a, int n) {
  a %= n;
  return a < 0 ? a + n : a;
}

// The 3-D stencil of one node: per axis the first node and the weights.
struct Stencil3 {
  Stencil1D s[3];
};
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
  for (std::size_t c : touched_) fx[c] = fy[c] = fz[c] = T(0);
  touched_.clear();
  const int n = width(kernel_);
  for (Eigen::Index i = 0; i < X.cols(); ++i) {
    const Stencil3 st = stencil3(kernel_, X, i);
    for (int c = 0; c < n; ++c) {
      const int z = wrap(st.s[2].i0 + c, p.nz);
      for (int b = 0; b < n; ++b) {
        int y = st.s[1].i0 + b;
        if (!p.walls) y = wrap(y, p.ny);
        if (y < 0 || y >= p.ny) continue;
        const double wyz = st.s[1].w[b] * st.s[2].w[c];
        for (int a = 0; a < n; ++a) {
          const double wt = st.s[0].w[a] * wyz;
          if (wt == 0.0) continue;
          const std::size_t cell = lat.index(wrap(st.s[0].i0 + a, p.nx), y, z);
          fx[cell] += T(wt * F(0, i));
          fy[cell] += T(wt * F(1, i));
          fz[cell] += T(wt * F(2, i));
          touched_.push_back(cell);
        }
      }
    }
  }
}

template <class T>
void interpolate(const lattice::Lattice<T>& lat, const Points& X, Kernel k, Points& U) {
  const lattice::Params& p = lat.params();
  U.setZero(3, X.cols());
  if (X.cols() == 0) return;
  // Block of cells covering every stencil (unwrapped coordinates).
  const double s = support(k);
  const Eigen::Vector3d lo = X.rowwise().minCoeff(), hi = X.rowwise().maxCoeff();
  int b0[3], bn[3];
  for (int a = 0; a < 3; ++a) {
    b0[a] = static_cast<int>(std::floor(lo[a] - s)) + 1;
    bn[a] = static_cast<int>(std::floor(hi[a] + s)) - b0[a] + 1;
  }
  std::vector<double> u(3 * static_cast<std::size_t>(bn[0]) * bn[1] * bn[2], 0.0);
  auto at = [&](int a, int b, int c) { return 3 * (static_cast<std::size_t>(a) + bn[0] * (static_cast<std::size_t>(b) + static_cast<std::size_t>(bn[1]) * c)); };
  for (int c = 0; c < bn[2]; ++c)
    for (int b = 0; b < bn[1]; ++b) {
      const int y = p.walls ? b0[1] + b : wrap(b0[1] + b, p.ny);
      if (y < 0 || y >= p.ny) continue;
      for (int a = 0; a < bn[0]; ++a) {
        const lattice::Macro m = lat.macro(wrap(b0[0] + a, p.nx), y, wrap(b0[2] + c, p.nz));
        double* v = &u[at(a, b, c)];
        v[0] = m.u[0];
        v[1] = m.u[1];
        v[2] = m.u[2];
      }
    }
  const int n = width(k);
  for (Eigen::Index i = 0; i < X.cols(); ++i) {
    const Stencil3 st = stencil3(k, X, i);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int c = 0; c < n; ++c)
      for (int b = 0; b < n; ++b) {
        const int y = st.s[1].i0 + b;  // unwrapped, as the block is
        if (p.walls && (y < 0 || y >= p.ny)) continue;
        const double wyz = st.s[1].w[b] * st.s[2].w[c];
        for (int a = 0; a < n; ++a) {
          const double* v = &u[at(st.s[0].i0 + a - b0[0], y - b0[1], st.s[2].i0 + c - b0[2])];
          const double wt = st.s[0].w[a] * wyz;
          sum += wt * Eigen::Vector3d(v[0], v[1], v[2]);
        }
      }
    U.col(i) = sum;
  }
}

template class Spreader<double>;
template class Spreader<float>;
template void interpolate<double>(const lattice::Lattice<double>&, const Points&, Kernel, Points&);
template void interpolate<float>(const lattice::Lattice<float>&, const Points&, Kernel, Points&);

}  // namespace rbcx::coupling
