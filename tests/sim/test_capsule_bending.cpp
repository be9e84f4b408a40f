// Validation of the bending force, coupled, with the Helfrich operator (the default model, c0 = 0)
// that the fluid-free tests verified (tests/membrane/test_bending_modes.cpp).
//
// 1. Small-deformation theory with bending (reference notes 1.1, re-derived for issue 14: the
//    normal balance of the l = 2 mode gains Helfrich's restoring pressure 24 kappa W / a^3):
//      D = (5/4)(3 + g) Ca_Gs / (2 + 18 Kb + 12 g Kb),  g = Gs/Ks,  Kb = kappa/(Gs a^2) = 3 bending,
//    so D with bending over D without is 1 / (1 + 9 Kb + 6 g Kb); for Skalak C = 1, g = 1/3.
//    Regazzi & Leonetti (arXiv 2602.15626) give the leading-order D as a function of
//    B = kappa/(Gs R^2) (abstract); Dupont et al. 2015 find bending negligible for thin shells,
//    whose B is small. Tolerance 10% (issue 14's acceptance; the ratio cancels most of the IB
//    kernel's radius excess, which is ~5% on D itself at R = 8).
// 2. The neo-Hookean capsule of reference notes 1.4: Ca = G = 0.05, kappa / (Es a^2) = 0.0375,
//    no reference curvature. Published steady D: 0.1334 to 0.164 (six sources, the notes'
//    +-12% spread); linear theory with bending: 0.140.
#include <gtest/gtest.h>

#include "capsule_setup.hpp"

using namespace rbcx;

TEST(BendingCapsule, SmallDeformationResponseToBendingMatchesTheory) {
  const double G = 0.005, bending = 0.0375, Kb = 3.0 * bending, g = 1.0 / 3.0;
  auto steady_D = [&](double b) {
    sim::Simulation run(validation::sphere_capsule(G, "skalak", b));
    run.run_to(1.0);  // relaxed by t* = 0.5 (relaxation time ~ G)
    return run.diagnostics().section.D_xy;
  };
  const double ratio = steady_D(bending) / steady_D(0.0);
  const double theory = 1.0 / (1.0 + 9.0 * Kb + 6.0 * g * Kb);  // 0.447
  EXPECT_NEAR(ratio / theory, 1.0, 0.10);
  RecordProperty("ratio", std::to_string(ratio));
  RecordProperty("theory", std::to_string(theory));
}

TEST(BendingCapsule, SteadyDeformationIsInThePublishedBand) {
  sim::Simulation run(validation::sphere_capsule(0.05, "neo-hookean", 0.0375));
  run.run_to(2.0);  // steady by t* = 1 with bending
  const sim::Diagnostics d = run.diagnostics();
  EXPECT_GE(d.section.D_xy, 0.1334);
  EXPECT_LE(d.section.D_xy, 0.164);
  EXPECT_NEAR(d.volume_rel, 1.0, 0.01);
  RecordProperty("D_xy", std::to_string(d.section.D_xy));
}
