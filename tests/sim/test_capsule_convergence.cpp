// Capsule convergence in resolution (issue 14; label `long`, on demand: the R = 16 runs take
// 10-40 minutes each on 2 cores). Each case runs at R = 8 (level 3), 12 and 16 (level 4) lattice
// spacings in the 10 R box; the excess over its reference must shrink with R, and the finest run
// must lie inside the reference band as published (reference notes 1.1, 1.2, 1.4).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "capsule_setup.hpp"
#include "stokes_capsule.hpp"

using namespace rbcx;

namespace {
struct Case {
  const char* name;
  const char* law;
  double G, bending, t_end;
  double low, high;  // the published band of steady D
};

double steady_D(const Case& c, double R) {
  sim::RunSetup s = validation::sphere_capsule(c.G, c.law, c.bending);
  s.flow.radius = R;
  s.cell.level = R < 10 ? 3 : 4;
  s.threads = 2;
  sim::Simulation run(s);
  run.run_to(c.t_end);
  return run.diagnostics().section.D_xy;
}

class CapsuleConvergence : public ::testing::TestWithParam<Case> {};
}  // namespace

TEST_P(CapsuleConvergence, ExcessShrinksAndTheFinestIsInTheBand) {
  const Case& c = GetParam();
  const double mid = 0.5 * (c.low + c.high);
  double D[3], excess[3];
  const double R[3] = {8.0, 12.0, 16.0};
  for (int k = 0; k < 3; ++k) {
    D[k] = steady_D(c, R[k]);
    excess[k] = D[k] / mid - 1.0;
    RecordProperty("D_R" + std::to_string(static_cast<int>(R[k])), std::to_string(D[k]));
  }
  EXPECT_LT(std::abs(excess[1]), std::abs(excess[0]));
  EXPECT_LT(std::abs(excess[2]), std::abs(excess[1]));
  EXPECT_GE(D[2], c.low);
  EXPECT_LE(D[2], c.high);
}

// Skalak C = 1: the linear theory 6.25 G has no spread; its +-10% (reference notes 1.1) is the
// band. Neo-Hookean: Ramanujan & Pozrikidis 1998 to Doddi & Bagchi 2008 (notes 1.2). With
// bending 0.0375: the six published values (notes 1.4).
INSTANTIATE_TEST_SUITE_P(
    Cases, CapsuleConvergence,
    ::testing::Values(Case{"skalak_G0_005", "skalak", 0.005, 0.0, 1.0, 0.9 * 6.25 * 0.005, 1.1 * 6.25 * 0.005},
                      Case{"skalak_G0_01", "skalak", 0.01, 0.0, 1.0, 0.9 * 6.25 * 0.01, 1.1 * 6.25 * 0.01},
                      Case{"neohookean_Ca0_05", "neo-hookean", 0.05, 0.0, 3.0, 0.261, 0.279},
                      Case{"neohookean_Ca0_1", "neo-hookean", 0.1, 0.0, 5.0, 0.382, 0.392},
                      Case{"neohookean_bending_Ca0_05", "neo-hookean", 0.05, 0.0375, 2.0, 0.1334, 0.164}),
    [](const auto& p) { return std::string(p.param.name); });

// Like with like (issue 14): the same membrane in the Stokes limit, with the lattice replaced by
// the boundary integral of unbounded Stokes flow (stokes_capsule.hpp). The lattice runs at
// Re = 0.01 (TRT, tau = 2) and both are read the references' way (nodes' D, notes 1.2); the
// lattice's distance to the boundary integral of its own mesh must shrink from R = 8 (level 3)
// to R = 12 (level 4): what is left at R = 12 is the lattice's (box, walls, kernel, Re).
TEST(CapsuleAgainstStokes, NeoHookeanCa01ApproachesTheStokesBoundaryIntegral) {
  const double G = 0.1, t_end = 3.0;
  double gap[2];
  for (int k = 0; k < 2; ++k) {
    const int level = 3 + k;
    sim::RunSetup s = validation::sphere_capsule(G, "neo-hookean");
    s.flow.radius = k == 0 ? 8.0 : 12.0;
    s.flow.Re = 0.01;
    s.flow.tau = 2.0;
    s.collision = lattice::Collision::trt;
    s.cell.level = level;
    s.threads = 2;
    sim::Simulation run(s);
    run.run_to(t_end);
    const double D_lattice = stokes::nodes_D(run.positions());

    stokes::StokesCapsule bi(stokes::unit_sphere(level), membrane::NeoHookean{1.0 / G});
    const double dt = level == 3 ? 0.01 : 0.005;  // stable below ~ G h (measured: D moves < 0.1% at half dt)
    while (bi.time() < t_end - 1e-9) bi.step(dt);
    const double D_stokes = stokes::nodes_D(bi.positions());
    gap[k] = D_lattice - D_stokes;
    RecordProperty("D_lattice_level" + std::to_string(level), std::to_string(D_lattice));
    RecordProperty("D_stokes_level" + std::to_string(level), std::to_string(D_stokes));
  }
  EXPECT_LT(std::abs(gap[1]), std::abs(gap[0]));
}
