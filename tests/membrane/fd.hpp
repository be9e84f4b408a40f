#pragma once
// Central finite differences of an energy, to check forces = -grad E.
#include <cmath>
#include <random>

#include "membrane/mesh.hpp"

namespace rbcx::membrane::testing {

// -dE/dx by central differences with step h, every coordinate.
template <class Energy>
Points fd_forces(const Points& x0, Energy&& energy, double h) {
  Points x = x0, f(3, x0.cols());
  for (Eigen::Index i = 0; i < x0.cols(); ++i)
    for (int a = 0; a < 3; ++a) {
      const double keep = x(a, i);
      x(a, i) = keep + h;
      const double ep = energy(x);
      x(a, i) = keep - h;
      const double em = energy(x);
      x(a, i) = keep;
      f(a, i) = -(ep - em) / (2.0 * h);
    }
  return f;
}

// The reference shape with every node moved by a random vector of length up to `amplitude`.
inline Points perturbed(const Points& x, double amplitude, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Points y = x;
  for (Eigen::Index i = 0; i < y.cols(); ++i)
    for (int a = 0; a < 3; ++a) y(a, i) += amplitude * u(rng);
  return y;
}

// ||a - b|| / ||b|| over all nodes.
inline double relative_error(const Points& a, const Points& b) { return (a - b).norm() / b.norm(); }

}  // namespace rbcx::membrane::testing
