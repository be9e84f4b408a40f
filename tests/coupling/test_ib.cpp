// Delta kernels and the immersed-boundary transfer.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <type_traits>

#include "coupling/ib.hpp"

using namespace rbcx;
using namespace rbcx::coupling;
using ::testing::HasSubstr;

namespace {
const Kernel kernels[] = {Kernel::two_point, Kernel::three_point, Kernel::four_point};

lattice::Lattice<double> box(int n) {
  lattice::Params p;
  p.nx = p.ny = p.nz = n;
  p.tau = 0.8;
  p.walls = false;
  p.force_field = true;
  return lattice::Lattice<double>(p);
}
}  // namespace

TEST(Delta, WeightsSumToOneWithZeroFirstMoment) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (Kernel k : kernels)
    for (int t = 0; t < 400; ++t) {
      // Random points, and points on and half-way between nodes (where the branches of phi meet).
      const double s = t < 200 ? u(rng) : 0.5 * (t - 200) / 4.0;
      const Stencil1D st = stencil(k, s);
      double sum = 0, first = 0;
      EXPECT_EQ(stencil_first(k, s), st.i0);
      for (int j = 0; j < width(k); ++j) {
        sum += st.w[j];
        first += st.w[j] * (st.i0 + j - s);
        EXPECT_GE(st.w[j], 0.0);
        // The branch-free closed forms are the kernel's own values.
        EXPECT_NEAR(st.w[j], phi(k, st.i0 + j - s), 2e-16) << name(k) << " s=" << s << " j=" << j;
      }
      EXPECT_NEAR(sum, 1.0, 1e-14) << name(k) << " s=" << s;
      EXPECT_NEAR(first, 0.0, 1e-14) << name(k) << " s=" << s;
      // Nothing of the kernel lies outside the stencil.
      EXPECT_EQ(phi(k, st.i0 - 1 - s), 0.0);
      EXPECT_EQ(phi(k, st.i0 + width(k) - s), 0.0);
    }
}

TEST(Delta, SeedKernelIsTheHatFunction) {
  EXPECT_DOUBLE_EQ(phi(Kernel::two_point, 0.25), 0.75);
  EXPECT_DOUBLE_EQ(phi(Kernel::two_point, -0.6), 0.4);
  EXPECT_EQ(phi(Kernel::two_point, 1.0), 0.0);
  EXPECT_NEAR(phi(Kernel::four_point, 0.0), 0.5, 1e-15);  // (3 + 1)/8
  EXPECT_NEAR(phi(Kernel::three_point, 0.0), 2.0 / 3.0, 1e-15);
}

TEST(Delta, ParsesTheSceneNamesAndRefusesOthers) {
  EXPECT_EQ(parse_kernel("2-point"), Kernel::two_point);
  EXPECT_EQ(parse_kernel("4-point"), Kernel::four_point);
  try {
    parse_kernel("gauss");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("\"2-point\", \"3-point\", \"4-point\""));
  }
}

TEST(ImmersedBoundary, SpreadingConservesTotalForceAndClearsItsOldCells) {
  for (Kernel k : kernels) {
    auto lat = box(12);
    Spreader<double> sp(k);
    Points X(3, 3), F(3, 3);
    X << 0.3, 5.5, 11.8,  //
        6.2, 0.1, 3.3,    //
        2.0, 7.7, 11.5;   // nodes near and across the periodic faces
    F << 1.0, -2.0, 0.5,  //
        0.25, 3.0, -1.0,  //
        -0.5, 1.5, 2.0;
    sp.spread(X, F, lat);
    for (int a = 0; a < 3; ++a) {
      double total = 0;
      for (int z = 0; z < 12; ++z)
        for (int y = 0; y < 12; ++y)
          for (int x = 0; x < 12; ++x) total += lat.force(a)[lat.index(x, y, z)];
      EXPECT_NEAR(total, F.row(a).sum(), 1e-13) << name(k);
    }
    // Spreading elsewhere leaves nothing of the first spread behind.
    X.array() += 3.0;
    sp.spread(X, Points::Zero(3, 3), lat);
    double rest = 0;
    for (int a = 0; a < 3; ++a)
      for (int z = 0; z < 12; ++z)
        for (int y = 0; y < 12; ++y)
          for (int x = 0; x < 12; ++x) rest += std::abs(lat.force(a)[lat.index(x, y, z)]);
    EXPECT_EQ(rest, 0.0);
  }
}

// Seed eq. 8 cell by cell: each cell holds F phi(x - X) phi(y - Y) phi(z - Z) (periodic
// distances), for nodes anywhere in a cell and across the periodic faces, in both precisions:
// the stencils computed for all three axes at once and the rows added as vectors give the
// kernel's own values.
template <class T>
void expect_kernel_products(Kernel k) {
  lattice::Params p;
  p.nx = 13;
  p.ny = 11;
  p.nz = 12;
  p.tau = 0.8;
  p.walls = false;
  p.force_field = true;
  lattice::Lattice<T> lat(p);
  Spreader<T> sp(k);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 14.0);
  for (int t = 0; t < 60; ++t) {
    Points X(3, 1), F(3, 1);
    X << u(rng), u(rng), u(rng);
    if (t < 6) X(t % 3, 0) = std::floor(X(t % 3, 0)) + (t < 3 ? 0.0 : 0.5);  // on a node, half-way
    F << 1.0, -2.0, 0.75;
    sp.spread(X, F, lat);
    auto dist = [](double a, double b, int n) {
      double d = std::fmod(a - b, n);
      if (d > 0.5 * n) d -= n;
      if (d < -0.5 * n) d += n;
      return d;
    };
    double worst = 0.0;
    for (int z = 0; z < p.nz; ++z)
      for (int y = 0; y < p.ny; ++y)
        for (int x = 0; x < p.nx; ++x) {
          const double w = phi(k, dist(x, X(0, 0), p.nx)) * phi(k, dist(y, X(1, 0), p.ny)) *
                           phi(k, dist(z, X(2, 0), p.nz));
          for (int a = 0; a < 3; ++a)
            worst = std::max(worst, std::abs(static_cast<double>(lat.force(a)[lat.index(x, y, z)]) - F(a, 0) * w));
        }
    const double tolerance = std::is_same_v<T, float> ? 2e-7 : 1e-15;  // a rounding of the largest term
    EXPECT_LT(worst, tolerance) << name(k) << " at " << X.transpose();
  }
}

TEST(ImmersedBoundary, SpreadingPutsTheKernelProductOnEveryCell) {
  for (Kernel k : kernels) {
    expect_kernel_products<double>(k);
    expect_kernel_products<float>(k);
  }
}

TEST(ImmersedBoundary, InterpolationIsExactForALinearField) {
  for (Kernel k : kernels) {
    lattice::Params p;
    p.nx = p.ny = p.nz = 16;
    p.tau = 0.9;
    p.wall_speed = 0.04;
    p.force_field = true;
    lattice::Lattice<double> lat(p);
    lat.init_shear();  // u = (gammadot (y - 7.5), 0, 0) exactly
    Points X(3, 4), U;
    X << 3.1, 8.0, 10.5, 7.25,  //
        4.4, 7.5, 9.9, 11.2,    //
        2.2, 13.6, 8.0, 0.4;
    interpolate(lat, X, k, U);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(U(0, i), lat.shear_rate() * (X(1, i) - 7.5), 1e-14) << name(k);
      EXPECT_NEAR(U(1, i), 0.0, 1e-14);
      EXPECT_NEAR(U(2, i), 0.0, 1e-14);
    }
  }
}

TEST(ImmersedBoundary, SpreadForceReachesTheFluidMomentumExactly) {
  // A point force spread into a periodic box adds exactly F to the momentum each step.
  auto lat = box(10);
  Spreader<double> sp(Kernel::four_point);
  Points X(3, 1), F(3, 1);
  X << 4.3, 5.6, 2.1;
  F << 1e-4, -2e-4, 3e-4;
  sp.spread(X, F, lat);
  lat.run(3);
  const auto j = lat.momentum();
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(j[a], 3.0 * F(a, 0), 1e-15);
}

// The coupled step interpolates the velocity the lattice step kept (Lattice::kept_velocity_row)
// instead of the populations: it must be the velocity interpolate() reads before that step, in
// a sheared channel with walls, near the x and z wrap and next to a wall, for every kernel; and
// a lattice not stepped since the last spread is an error, not a silent zero.
template <class T>
void kept_matches_populations(double tol) {
  for (Kernel k : kernels) {
    lattice::Params p;
    p.nx = 20;
    p.ny = 18;
    p.nz = 16;
    p.tau = 0.9;
    p.wall_speed = 0.04;
    p.force_field = true;
    lattice::Lattice<T> lat(p);
    lat.init_shear();
    Points X(3, 5), F(3, 5);
    X << 0.3, 8.0, 19.6, 7.25, 10.1,  //
        4.4, 7.5, 9.9, 16.8, 0.6,       //
        2.2, 15.6, 8.0, 0.4, 7.7;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> f(-1e-3, 1e-3);
    for (Eigen::Index i = 0; i < F.size(); ++i) F.data()[i] = f(rng);
    Spreader<T> sp(k);
    // Two steps, so both parities of the AA pattern keep the velocity.
    for (int step = 0; step < 2; ++step) {
      sp.spread(X, F, lat);
      Points before, kept;
      interpolate(lat, X, k, before);
      lat.step();
      interpolate_kept(lat, sp, kept);
      for (Eigen::Index i = 0; i < X.cols(); ++i)
        for (int a = 0; a < 3; ++a)
          EXPECT_NEAR(kept(a, i), before(a, i), tol) << name(k) << " node " << i << " step " << step;
    }
    // One node spread, then a position 8 planes away: rows without a kept velocity.
    Points one(3, 1), f1(3, 1), far(3, 1), U;
    one << 10.2, 9.1, 4.3;
    f1 << 1e-4, 0, 0;
    far << 10.2, 9.1, 12.3;
    sp.spread(one, f1, lat);
    lat.step();
    EXPECT_NO_THROW(interpolate_kept(lat, sp, U));
    Spreader<T> other(k);  // spread from elsewhere into a lattice not stepped since
    other.spread(far, f1, lat);
    EXPECT_THROW(interpolate_kept(lat, other, U), std::logic_error) << name(k);
  }
}

TEST(ImmersedBoundary, KeptVelocityIsTheVelocityBeforeTheStep) {
  kept_matches_populations<double>(1e-15);
  kept_matches_populations<float>(1e-7);
}
