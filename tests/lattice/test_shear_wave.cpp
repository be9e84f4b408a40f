// Decay of a sinusoidal shear wave u_x = U sin(k y) in a periodic box: the amplitude falls as
// exp(-nu k^2 t) with nu = (tau - 1/2) / 3, up to the scheme's O(k^2) dispersion.
#include <gtest/gtest.h>

#include <cmath>

#include "lattice/lattice.hpp"

using namespace rbcx::lattice;

namespace {
// Measured viscosity from the amplitude decay between t1 and t2 (after the start-up transient).
template <class T>
double measured_nu(Collision c, double tau, int L) {
  Params p;
  p.nx = 1;
  p.ny = L;
  p.nz = 2;
  p.tau = tau;
  p.collision = c;
  p.walls = false;
  Lattice<T> lat(p);
  const double k = 2.0 * M_PI / L, U = 0.01;
  lat.init_velocity([&](int, int y, int) { return std::array<double, 3>{U * std::sin(k * y), 0.0, 0.0}; });
  auto amplitude = [&] {
    double a = 0.0;
    for (int y = 0; y < L; ++y) a += lat.macro(0, y, 0).u[0] * std::sin(k * y);
    return 2.0 * a / L;
  };
  const double nu = (tau - 0.5) / 3.0;
  const long t1 = 20, t2 = t1 + static_cast<long>(1.0 / (nu * k * k));  // one e-fold
  lat.run(t1);
  const double a1 = amplitude();
  lat.run(t2 - t1);
  const double a2 = amplitude();
  return std::log(a1 / a2) / (k * k * (t2 - t1));
}
}  // namespace

TEST(LatticeShearWave, DecaysAtTheLatticeViscosity) {
  for (Collision c : {Collision::bgk, Collision::trt})
    for (double tau : {0.6, 0.8, 1.0, 1.5}) {
      const double nu = (tau - 0.5) / 3.0;
      const double k = 2.0 * M_PI / 64;
      const double e64 = std::abs(measured_nu<double>(c, tau, 64) / nu - 1.0);
      const double e32 = std::abs(measured_nu<double>(c, tau, 32) / nu - 1.0);
      // The dispersion error is O(k^2): bounded by k^2 itself (1% at L = 64) ...
      EXPECT_LT(e64, k * k) << name(c) << " tau=" << tau;
      // ... and falls by 4 when the wavelength doubles (BGK at tau = 1 is better still, O(k^4),
      // and sits at the 1e-7 level, where the order is not measurable).
      if (e32 > 1e-4) {
        EXPECT_NEAR(std::log2(e32 / e64), 2.0, 0.1) << name(c) << " tau=" << tau;
      }
    }
}
