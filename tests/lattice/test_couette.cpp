// Couette flow between the moving walls: the steady profile is exactly u = gammadot y for BGK
// and TRT at any tau (half-way bounce-back is exact for a linear profile).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lattice/lattice.hpp"

using namespace rbcx::lattice;

namespace {
// Largest |u_x - gammadot y| / U over the box, plus the largest |u_y|, |u_z| / U.
template <class T>
double profile_error(const Lattice<T>& lat) {
  const Params& p = lat.params();
  const double g = lat.shear_rate();
  double e = 0.0;
  for (int z = 0; z < p.nz; ++z)
    for (int y = 0; y < p.ny; ++y)
      for (int x = 0; x < p.nx; ++x) {
        const Macro m = lat.macro(x, y, z);
        e = std::max({e, std::abs(m.u[0] - g * lat.y_centred(y)), std::abs(m.u[1]), std::abs(m.u[2])});
      }
  return e / p.wall_speed;
}

Params couette(Collision c, double tau, double U) {
  Params p;
  p.nx = 3;
  p.ny = 12;
  p.nz = 2;
  p.tau = tau;
  p.collision = c;
  p.wall_speed = U;
  return p;
}
}  // namespace

TEST(LatticeCouette, SteadyProfileFromRestIsExactlyLinear) {
  for (Collision c : {Collision::bgk, Collision::trt})
    for (double tau : {0.6, 1.0, 2.0})
      for (double U : {0.01, 0.05, 0.1}) {
        Lattice<double> lat(couette(c, tau, U));
        // Slowest mode decays as exp(-nu (pi/H)^2 t); run until it is far below 1e-10.
        const double nu = (tau - 0.5) / 3.0;
        const long steps = static_cast<long>(30.0 * 12 * 12 / (M_PI * M_PI * nu)) | 1;
        lat.run(steps);
        EXPECT_LT(profile_error(lat), 1e-10) << name(c) << " tau=" << tau << " U=" << U;
      }
}

TEST(LatticeCouette, ShearInitialisationStartsAtSteadyFlow) {
  for (Collision c : {Collision::bgk, Collision::trt})
    for (double tau : {0.6, 1.0, 2.0}) {
      Lattice<double> lat(couette(c, tau, 0.05));
      lat.init_shear();
      EXPECT_LT(profile_error(lat), 1e-13);
      for (long n : {1, 2, 37}) {
        lat.run(n);
        EXPECT_LT(profile_error(lat), 1e-12) << name(c) << " tau=" << tau << " after " << lat.steps();
      }
      EXPECT_NEAR(lat.mass(), static_cast<double>(lat.cells()), 1e-12 * lat.cells());
    }
}
