// Single-precision populations against double: the shifted storage h = f - w keeps the flow's
// digits, so the velocity error stays near float's epsilon times the flow scale.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lattice/lattice.hpp"

using namespace rbcx::lattice;

namespace {
template <class T>
Lattice<T> sheared_forced(long steps) {
  Params p;
  p.nx = 8;
  p.ny = 16;
  p.nz = 6;
  p.tau = 0.8;
  p.collision = Collision::trt;
  p.wall_speed = 0.02;
  p.force_field = true;
  Lattice<T> lat(p);
  lat.init_shear();
  // A localised force pair, as the membrane would spread.
  lat.force(0)[lat.index(4, 7, 3)] = T(2e-4);
  lat.force(0)[lat.index(4, 9, 3)] = T(-2e-4);
  lat.run(steps);
  return lat;
}
}  // namespace

TEST(LatticePrecision, FloatVelocitiesTrackDoubleWithinFloatRoundoff) {
  const long steps = 2000;
  const Lattice<double> d = sheared_forced<double>(steps);
  const Lattice<float> f = sheared_forced<float>(steps);
  const double U = d.params().wall_speed;
  double err = 0.0, drho = 0.0;
  for (int z = 0; z < 6; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 8; ++x) {
        const Macro a = d.macro(x, y, z), b = f.macro(x, y, z);
        for (int k = 0; k < 3; ++k) err = std::max(err, std::abs(a.u[k] - b.u[k]) / U);
        drho = std::max(drho, std::abs(a.rho - b.rho));
      }
  RecordProperty("float_vs_double_velocity_error", std::to_string(err));
  // float epsilon is 6e-8; 2000 steps of roundoff on O(1e-2) velocities stay well below 1e-4 of U.
  EXPECT_LT(err, 1e-4);
  EXPECT_LT(drho, 1e-5);
  std::printf("float vs double after %ld steps: max |du|/U = %.3g, max |drho| = %.3g\n", steps, err, drho);
}
