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

// Like with like with the band's own code (issue 14). Basilisk's nh_shear.c (the notes' 1.2
// source): an 8 a box between moving walls, Re = 0.01, a = 16 grid spacings (MAXLEVEL 7), 2562
// nodes (LAG_LEVEL 4), D read from the nodes; and its membrane force, which multiplies dW/dlambda
// by each triangle's present area (lagrangian_caps/elasticity-ft.h; here cell.force_area =
// "deformed", membrane/elastic.hpp). Given that set-up and that force, the lattice must follow
// Basilisk's fine run (high_res_ca0.1.txt) at t* = 0.5, 1, 2, 3 within the difference between
// its fine and coarse runs at steady state (0.382 against 0.375, 1.8%: the reference's own
// spread; it has no other). One R = 16 run, about 20 minutes on 2 cores: on demand only.
TEST(CapsuleLikeBasilisk, NeoHookeanCa01WithItsForceWeightingFollowsItsFineRun) {
  const double G = 0.1;
  sim::RunSetup s = validation::sphere_capsule(G, "neo-hookean");
  s.force_area = membrane::ForceArea::deformed;
  s.flow.radius = 16.0;
  s.flow.box = 8.0;
  s.flow.Re = 0.01;
  s.flow.tau = 2.0;  // TRT at tau = 2: a third of BGK's steps at tau = 1, the same D (README)
  s.collision = lattice::Collision::trt;
  s.cell.level = 4;
  s.threads = 2;
  sim::Simulation run(s);
  const double t[4] = {0.5, 1.0, 2.0, 3.0};
  const double basilisk[4] = {0.2045, 0.3123, 0.3754, 0.382};
  const double spread = 0.382 / 0.375 - 1.0;
  for (int k = 0; k < 4; ++k) {
    run.run_to(t[k]);
    const double D = stokes::nodes_D(run.positions());
    RecordProperty("D_t" + std::to_string(t[k]), std::to_string(D));
    EXPECT_NEAR(D / basilisk[k], 1.0, spread) << "t* = " << t[k];
  }
}
