// The fused, in-place AA sweep (both parities, vector kernels with their row tails, forced and
// unforced rows, kept velocities, moving walls) against the textbook step written out plainly:
// collide every cell, push each population to x + c_i, bounce it back at a wall with Ladd's
// term, wrap x and z. Formulas from collide.hpp's header (seed eq. 1-3, Guo et al. 2002) and
// lattice.hpp's (walls), evaluated in double on a two-lattice copy.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "lattice/lattice.hpp"

using namespace rbcx::lattice;
using namespace rbcx::lattice::d3q19;

namespace {

struct Field {
  int nx, ny, nz;
  std::vector<double> f;  // [cell][i]
  double& at(int x, int y, int z, int i) { return f[((static_cast<std::size_t>(z) * ny + y) * nx + x) * Q + i]; }
};

// One textbook step: TRT (BGK when omega- = omega+) with the Guo source, then push streaming.
Field reference_step(Field in, const Params& p, const std::vector<double>& F) {
  const double op = 1.0 / p.tau;
  const double om = p.collision == Collision::trt ? 1.0 / tau_minus(p) : op;
  const bool guo = p.forcing == Forcing::guo;
  Field out = in;
  for (int z = 0; z < in.nz; ++z)
    for (int y = 0; y < in.ny; ++y)
      for (int x = 0; x < in.nx; ++x) {
        const std::size_t cell = (static_cast<std::size_t>(z) * in.ny + y) * in.nx + x;
        const double* g = &in.f[cell * Q];
        const double fx = F[3 * cell], fy = F[3 * cell + 1], fz = F[3 * cell + 2];
        double rho = 0, j[3] = {0, 0, 0};
        for (int i = 0; i < Q; ++i) {
          rho += g[i];
          for (int a = 0; a < 3; ++a) j[a] += c[i][a] * g[i];
        }
        const double u[3] = {(j[0] + (guo ? 0.5 * fx : 0.0)) / rho, (j[1] + (guo ? 0.5 * fy : 0.0)) / rho,
                             (j[2] + (guo ? 0.5 * fz : 0.0)) / rho};
        const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        const double uF = u[0] * fx + u[1] * fy + u[2] * fz;
        double feq[Q], S[Q];
        for (int i = 0; i < Q; ++i) {
          const double cu = c[i][0] * u[0] + c[i][1] * u[1] + c[i][2] * u[2];
          const double cF = c[i][0] * fx + c[i][1] * fy + c[i][2] * fz;
          feq[i] = w[i] * rho * (1 + 3 * cu + 4.5 * cu * cu - 1.5 * uu);
          S[i] = guo ? w[i] * (3 * (cF - uF) + 9 * cu * cF) : 3 * w[i] * cF;
        }
        for (int i = 0; i < Q; ++i) {
          const int k = opposite(i);
          const double fp = 0.5 * (g[i] + g[k]), fm = 0.5 * (g[i] - g[k]);
          const double ep = 0.5 * (feq[i] + feq[k]), em = 0.5 * (feq[i] - feq[k]);
          const double sp = 0.5 * (S[i] + S[k]), sm = 0.5 * (S[i] - S[k]);
          const double post = g[i] - op * (fp - ep) - om * (fm - em) + (guo ? (1 - 0.5 * op) * sp : 0.0) +
                              (guo ? 1 - 0.5 * om : 1.0) * sm;
          const int yd = y + c[i][1];
          if (p.walls && (yd < 0 || yd >= in.ny)) {
            const double uw = yd < 0 ? -p.wall_speed : p.wall_speed;
            out.at(x, y, z, k) = post - 6 * w[i] * c[i][0] * uw;
          } else {
            const int xd = (x + c[i][0] + in.nx) % in.nx, zd = (z + c[i][2] + in.nz) % in.nz;
            out.at(xd, (yd + in.ny) % in.ny, zd, i) = post;
          }
        }
      }
  return out;
}

template <class T>
double worst_difference_over_steps(const Params& p, bool some_rows, int steps) {
  Lattice<T> lat(p);
  // A swirl with a gradient in every direction, so every population differs from its
  // neighbours'; a few steps from this equilibrium give non-equilibrium parts too.
  lat.init_velocity([&](int x, int y, int z) {
    return std::array<double, 3>{0.03 * std::sin(0.7 * y + 0.3 * z) + 0.01 * std::cos(1.3 * x),
                                 0.02 * std::sin(0.9 * x + 0.5 * z), 0.025 * std::cos(0.6 * x + 0.8 * y)};
  });
  std::vector<double> F(3 * lat.cells(), 0.0);
  for (int z = 0; z < p.nz; ++z)
    for (int y = 0; y < p.ny; ++y)
      for (int x = 0; x < p.nx; ++x) {
        const bool inside = !some_rows || (y >= 1 && y <= 3 && z >= 1 && z <= 2);
        if (!inside) continue;
        const std::size_t cell = (static_cast<std::size_t>(z) * p.ny + y) * p.nx + x;
        const std::size_t k = lat.index(x, y, z);
        F[3 * cell] = 2e-4 * std::sin(0.5 * x + y);
        F[3 * cell + 1] = -1e-4 * std::cos(0.4 * z + x);
        F[3 * cell + 2] = 1.5e-4 * std::sin(0.3 * x * y + z);
        for (int a = 0; a < 3; ++a) {
          lat.force(a)[k] = static_cast<T>(F[3 * cell + a]);
          F[3 * cell + a] = static_cast<double>(lat.force(a)[k]);  // what the kernel sees
        }
      }
  if (some_rows) lat.set_force_rows(1, 3, 1, 2);
  Field ref{p.nx, p.ny, p.nz, std::vector<double>(lat.cells() * Q)};
  for (int z = 0; z < p.nz; ++z)
    for (int y = 0; y < p.ny; ++y)
      for (int x = 0; x < p.nx; ++x) lat.populations(x, y, z, &ref.at(x, y, z, 0));
  double worst = 0.0;
  for (int s = 0; s < steps; ++s) {
    lat.step();
    ref = reference_step(ref, p, F);
    for (int z = 0; z < p.nz; ++z)
      for (int y = 0; y < p.ny; ++y)
        for (int x = 0; x < p.nx; ++x) {
          double g[Q];
          lat.populations(x, y, z, g);
          for (int i = 0; i < Q; ++i) worst = std::max(worst, std::abs(g[i] - ref.at(x, y, z, i)));
        }
  }
  return worst;
}

Params box(int nx) {
  Params p;
  p.nx = nx;
  p.ny = 6;
  p.nz = 5;
  p.tau = 0.8;
  p.collision = Collision::trt;
  p.wall_speed = 0.04;
  p.force_field = true;
  p.threads = 2;
  return p;
}

}  // namespace

// Row lengths below, at and above one vector (8 doubles, 16 floats), whole vectors and tails of
// every kind, and rows of one and two cells (both ends of the periodic x wrap in one vector); the force in every row, and in a block of rows only (the rest take the unforced
// update, and the forced ones keep their velocity).
TEST(LatticeSweep, MatchesThePlainStepInDouble) {
  for (int nx : {1, 2, 3, 8, 13, 16, 24, 29})
    for (bool some_rows : {false, true})
      for (Forcing fm : {Forcing::guo, Forcing::luo}) {
        Params p = box(nx);
        p.forcing = fm;
        // Populations are O(0.1); double round-off over 6 steps is ~1e-16 of that.
        EXPECT_LT(worst_difference_over_steps<double>(p, some_rows, 6), 1e-14)
            << "nx " << nx << (some_rows ? ", force in some rows" : ", force everywhere") << ", " << name(fm);
      }
}

TEST(LatticeSweep, MatchesThePlainStepInFloat) {
  for (int nx : {1, 5, 16, 21, 32, 40})
    for (bool some_rows : {false, true}) {
      Params p = box(nx);
      // Stored as f - w in float: each step rounds at ~6e-8 of the deviations (<= 0.1 here).
      EXPECT_LT(worst_difference_over_steps<float>(p, some_rows, 6), 1e-7)
          << "nx " << nx << (some_rows ? ", force in some rows" : ", force everywhere");
    }
}

TEST(LatticeSweep, MatchesThePlainStepWithBgkAndNoWalls) {
  Params p = box(13);
  p.collision = Collision::bgk;
  p.walls = false;
  p.wall_speed = 0.0;
  EXPECT_LT(worst_difference_over_steps<double>(p, false, 6), 1e-14);
}
