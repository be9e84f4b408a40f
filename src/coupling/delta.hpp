#pragma once
// Discrete delta functions of the immersed-boundary method (reference notes, section 6.4); the
// 3-D kernel is the product of three 1-D ones (seed eq. 9). Each 1-D kernel sums to 1 over the
// lattice and has zero first moment, so spreading conserves force and torque to first order and
// interpolation reproduces linear velocity fields exactly.
#include <cmath>
#include <string>

#include "common/names.hpp"

namespace rbcx::coupling {

enum class Kernel {
  two_point,    // 1 - |r| for |r| < 1: the seed's eq. 10
  three_point,  // Roma, Peskin & Berger 1999
  four_point,   // Peskin 2002
};

inline constexpr Name<Kernel> kernel_names[] = {
    {Kernel::two_point, "2-point", "2-point", "linear hat, the seed's eq. 10"},
    {Kernel::three_point, "3-point", "3-point", "Roma, Peskin & Berger 1999"},
    {Kernel::four_point, "4-point", "4-point", "Peskin 2002 (default)"},
};
Kernel parse_kernel(const std::string& name);  // throws std::invalid_argument naming the allowed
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

// The lattice nodes i0 .. i0 + width - 1 that a point at coordinate s touches along one axis
// (the integers in (s - support, s + support]), with their weights. Cell centres sit at integer
// coordinates.
struct Stencil1D {
  int i0;
  double w[4];
};
// Closed forms with one square root and no branch (a node's 12 kernel values are a good part of
// spreading's time, and which branch of phi a weight takes is a coin toss for the predictor).
// With t the offset from the nearest lower (2-, 4-point) or nearest (3-point) node:
//   2-point: 1 - t, t;
//   3-point: the middle weight phi(t); the outer two from sum 1 and zero first moment,
//            (1 - w0 -+ t)/2 (Roma, Peskin & Berger's kernel has both properties exactly);
//   4-point: phi(t) and phi(1 - t) share sqrt(1 + 4t - 4t^2), and Peskin's kernel has
//            phi(r) + phi(r + 2) = 1/2, which gives the outer two.
// Each equals phi(k, i0 + j - s) to rounding (tested).
inline Stencil1D stencil(Kernel k, double s) {
  switch (k) {
    case Kernel::two_point: {
      const double f = std::floor(s), t = s - f;
      return {static_cast<int>(f), {1.0 - t, t, 0.0, 0.0}};
    }
    case Kernel::three_point: {
      const double m = std::floor(s + 0.5), t = s - m;
      const double w0 = (1.0 + std::sqrt(1.0 - 3.0 * t * t)) / 3.0;
      return {static_cast<int>(m) - 1, {0.5 * (1.0 - w0 - t), w0, 0.5 * (1.0 - w0 + t), 0.0}};
    }
    case Kernel::four_point: {
      const double f = std::floor(s), t = s - f;
      const double q = std::sqrt(1.0 + 4.0 * t - 4.0 * t * t);
      return {static_cast<int>(f) - 1,
              {0.125 * (3.0 - 2.0 * t - q), 0.125 * (3.0 - 2.0 * t + q), 0.125 * (1.0 + 2.0 * t + q),
               0.125 * (1.0 + 2.0 * t - q)}};
    }
  }
  return {0, {0, 0, 0, 0}};
}

// The first node of the stencil at s (monotone in s: the first node of the lowest point is the
// lowest first node).
inline int stencil_first(Kernel k, double s) {
  switch (k) {
    case Kernel::two_point: return static_cast<int>(std::floor(s));
    case Kernel::three_point: return static_cast<int>(std::floor(s + 0.5)) - 1;
    case Kernel::four_point: return static_cast<int>(std::floor(s)) - 1;
  }
  return 0;
}

}  // namespace rbcx::coupling
