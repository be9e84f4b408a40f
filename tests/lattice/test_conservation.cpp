// Exact conservation laws of the stream-collide step: mass with moving walls and forcing,
// momentum gain of exactly F per cell and step in a periodic box.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "lattice/lattice.hpp"

using namespace rbcx::lattice;

namespace {
struct Model {
  Collision collision;
  Forcing forcing;
};
const Model models[] = {{Collision::bgk, Forcing::guo},
                        {Collision::trt, Forcing::guo},
                        {Collision::bgk, Forcing::luo},
                        {Collision::trt, Forcing::luo}};
}  // namespace

TEST(LatticeConservation, MassWithMovingWallsAndForceOver1e4Steps) {
  for (const Model& m : models) {
    Params p;
    p.nx = 11;
    p.ny = 10;
    p.nz = 7;
    p.tau = 0.7;
    p.collision = m.collision;
    p.forcing = m.forcing;
    p.wall_speed = 0.05;
    p.force_field = true;
    Lattice<double> lat(p);
    lat.init_shear();
    // A smooth non-uniform force blob, like a spread membrane force.
    for (int z = 0; z < p.nz; ++z)
      for (int y = 0; y < p.ny; ++y)
        for (int x = 0; x < p.nx; ++x) {
          const double r2 = std::pow(x - 5.0, 2) + std::pow(y - 4.5, 2) + std::pow(z - 3.0, 2);
          const std::size_t k = lat.index(x, y, z);
          lat.force(0)[k] = 1e-4 * std::exp(-r2 / 4.0);
          lat.force(1)[k] = -2e-4 * std::exp(-r2 / 3.0);
          lat.force(2)[k] = 5e-5 * std::exp(-r2 / 5.0) * (x - 5.0);
        }
    const double m0 = lat.mass();
    EXPECT_NEAR(m0, static_cast<double>(lat.cells()), 1e-12 * lat.cells());
    lat.run(10000);
    EXPECT_LE(std::abs(lat.mass() - m0) / m0, 1e-12) << name(m.collision) << "/" << name(m.forcing);
    lat.step();  // the other parity too
    EXPECT_LE(std::abs(lat.mass() - m0) / m0, 1e-12) << name(m.collision) << "/" << name(m.forcing);
  }
}

TEST(LatticeConservation, UniformForceAddsExactlyFPerCellAndStep) {
  for (const Model& m : models) {
    Params p;
    p.nx = 6;
    p.ny = 5;
    p.nz = 4;
    p.tau = 0.9;
    p.collision = m.collision;
    p.forcing = m.forcing;
    p.walls = false;
    p.force_field = true;
    Lattice<double> lat(p);
    const double F[3] = {1e-5, -2e-5, 3e-5};
    lat.set_uniform_force(F[0], F[1], F[2]);
    const double n = static_cast<double>(lat.cells());
    for (int s = 0; s < 7; ++s) {
      const auto j0 = lat.momentum();
      lat.step();
      const auto j1 = lat.momentum();
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(j1[a] - j0[a], n * F[a], 1e-12 * n * std::abs(F[a]))
            << name(m.collision) << "/" << name(m.forcing) << " step " << s << " axis " << a;
    }
    // The momentum after s steps is s F per cell: nothing lost between steps either.
    const auto j = lat.momentum();
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(j[a], 7 * n * F[a], 1e-11 * n * std::abs(F[a]));
  }
}

TEST(LatticeConservation, StepIsIndependentOfThreadCount) {
  auto run = [](int threads) {
    Params p;
    p.nx = 9;
    p.ny = 8;
    p.nz = 7;
    p.tau = 0.75;
    p.collision = Collision::trt;
    p.wall_speed = 0.03;
    p.force_field = true;
    p.threads = threads;
    Lattice<double> lat(p);
    lat.init_shear();
    lat.force(1)[lat.index(4, 3, 2)] = 1e-3;
    lat.run(51);
    return lat.macro(4, 4, 3).u[1];
  };
  EXPECT_EQ(run(1), run(2));  // bit-identical: every cell is updated independently
}
