#pragma once
// Discrete delta functions of the immersed-boundary method (reference notes, section 6.4); the
// 3-D kernel is the product of three 1-D ones (seed eq. 9). Each 1-D kernel sums to 1 over the
// lattice and has zero first moment, so spreading conserves force and torque to first order and
// interpolation reproduces linear velocity fields exactly.
#include <cmath>
#include <string>

namespace rbcx::coupling {

enum class Kernel {
  two_point,    // 1 - |r| for |r| < 1: the seed's eq. 10
  three_point,  // Roma, Peskin & Berger 1999
  four_point,   // Peskin 2002
};

Kernel parse_kernel(const std::string& name);  // "2-point" | "3-point" | "4-point"
const char* name(Kernel k);

// Half-width of the support in lattice spacings: phi(r) = 0 for |r| >= support.
constexpr double support(Kernel k) { return k == Kernel::two_point ? 1.0 : (k == Kernel::three_point ? 1.5 : 2.0); }
// Lattice nodes touched per axis.
constexpr int width(Kernel k) { return k == Kernel::two_point ? 2 : (k == Kernel::three_point ? 3 : 4); }

inline double phi(Kernel k, double r) {
  const double a = std::abs(r);
  switch (k) {
    case Kernel::two_point: return a < 1.0 ? 1.0 - a : 0.0;
    case Kernel::three_point:
      if (a < 0.5) return (1.0 + std::sqrt(1.0 - 3.0 * a * a)) / 3.0;
      if (a < 1.5) return (5.0 - 3.0 * a - std::sqrt(-2.0 + 6.0 * a - 3.0 * a * a)) / 6.0;
      return 0.0;
    case Kernel::four_point:
      if (a < 1.0) return (3.0 - 2.0 * a + std::sqrt(1.0 + 4.0 * a - 4.0 * a * a)) / 8.0;
      if (a < 2.0) return (5.0 - 2.0 * a - std::sqrt(-7.0 + 12.0 * a - 4.0 * a * a)) / 8.0;
      return 0.0;
  }
  return 0.0;
}

// The lattice nodes i0 .. i0 + width - 1 that a point at coordinate s touches along one axis,
// with their weights. Cell centres sit at integer coordinates.
struct Stencil1D {
  int i0;
  double w[4];
};
inline Stencil1D stencil(Kernel k, double s) {
  const int n = width(k);
  // First node: the smallest integer within the support, i.e. > s - support.
  Stencil1D st{static_cast<int>(std::floor(s - support(k))) + 1, {0, 0, 0, 0}};
  for (int j = 0; j < n; ++j) st.w[j] = phi(k, st.i0 + j - s);
  return st;
}

}  // namespace rbcx::coupling
