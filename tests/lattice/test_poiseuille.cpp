// Body-force Poiseuille flow between resting half-way walls at y = -1/2 and y = ny - 1/2:
//   u(y) = F / (2 nu) (y + 1/2) (ny - 1/2 - y),   nu = (tau - 1/2) / 3.
// TRT with Lambda = 3/16 and BGK at tau = 1/2 + sqrt(3)/4 (where Lambda = 3/16 too) are exact;
// BGK elsewhere has a wall-slip error whose relative size falls as 1/ny^2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lattice/lattice.hpp"

using namespace rbcx::lattice;

namespace {
constexpr double force = 1e-6;

// Max relative error of the steady profile against the parabola (relative to its peak).
double poiseuille_error(Collision c, double tau, int ny) {
  Params p;
  p.nx = 2;
  p.ny = ny;
  p.nz = 1;
  p.tau = tau;
  p.collision = c;
  p.force_field = true;
  Lattice<double> lat(p);
  lat.set_uniform_force(force, 0.0, 0.0);
  const double nu = (tau - 0.5) / 3.0;
  // 30 e-folds of the slowest transient mode exp(-nu (pi/ny)^2 t).
  lat.run(static_cast<long>(30.0 * ny * ny / (M_PI * M_PI * nu)));
  const double peak = force / (8.0 * nu) * ny * ny;
  double e = 0.0;
  for (int y = 0; y < ny; ++y) {
    const double exact = force / (2.0 * nu) * (y + 0.5) * (ny - 0.5 - y);
    const Macro m = lat.macro(1, y, 0);
    e = std::max({e, std::abs(m.u[0] - exact) / peak, std::abs(m.u[1]) / peak});
  }
  return e;
}
}  // namespace

TEST(LatticePoiseuille, TrtMagicIsExactForEveryTau) {
  for (double tau : {0.6, 0.8, 1.0, 1.5, 2.0})
    EXPECT_LT(poiseuille_error(Collision::trt, tau, 16), 1e-10) << "tau=" << tau;
}

TEST(LatticePoiseuille, BgkIsExactAtItsMagicTau) {
  EXPECT_LT(poiseuille_error(Collision::bgk, 0.5 + std::sqrt(3.0) / 4.0, 16), 1e-10);
}

TEST(LatticePoiseuille, BgkErrorElsewhereIsSecondOrderInWidth) {
  for (double tau : {0.6, 1.5}) {
    const double e8 = poiseuille_error(Collision::bgk, tau, 8);
    const double e16 = poiseuille_error(Collision::bgk, tau, 16);
    const double e32 = poiseuille_error(Collision::bgk, tau, 32);
    EXPECT_GT(e8, 1e-6) << "tau=" << tau << ": BGK away from its magic tau should show wall slip";
    // Observed order of convergence log2(e(n)/e(2n)) = 2 within 5%.
    EXPECT_NEAR(std::log2(e8 / e16), 2.0, 0.1) << "tau=" << tau;
    EXPECT_NEAR(std::log2(e16 / e32), 2.0, 0.1) << "tau=" << tau;
  }
}
