// Validation: an initially spherical Skalak capsule (C = 1, no bending) in simple shear against
// the small-deformation theory (reference notes, section 1.1): steady D = 6.25 G, initial growth
// dD/dt* = 1/2, inclination towards 45 degrees. Tolerance 10% at G <= 0.01, from the notes
// (finite-resolution IBM enlarges the effective radius: measured excess 9% at R = 6, 5.6% at
// R = 8, so R = 8 is used here).
#include <gtest/gtest.h>

#include <cmath>

#include "capsule_setup.hpp"

using namespace rbcx;


class SphericalCapsule : public ::testing::TestWithParam<double> {};

TEST_P(SphericalCapsule, MatchesSmallDeformationTheory) {
  const double G = GetParam();
  sim::Simulation run(validation::sphere_capsule(G, "skalak"));
  // Deformation along the extensional axis (45 deg), signed: the icosphere's own section is
  // 0.1% anisotropic along -45 deg at t = 0, which the signed measure subtracts cleanly.
  auto D45 = [&run] {
    const sim::Section s = run.diagnostics().section;
    return s.D_xy * std::cos(2.0 * (s.theta_deg - 45.0) * M_PI / 180.0);
  };
  // The membrane relaxes on t* ~ D/(1/2) = 12.5 G (0.06 at G = 0.005): measure well before.
  const double D0 = D45();
  run.run_to(0.004);
  EXPECT_NEAR((D45() - D0) / 0.004 / 0.5, 1.0, 0.10) << "initial growth dD/dt*";
  run.run_to(1.0);  // the transient is over by t* = 0.5 (relaxation time ~ G)
  const sim::Diagnostics d = run.diagnostics();
  EXPECT_NEAR(d.section.D_xy / (6.25 * G), 1.0, 0.10) << "steady D";
  EXPECT_NEAR(d.section.theta_deg, 45.0, 5.0);
  EXPECT_LT(d.section.theta_deg, 45.0);  // the O(G) correction turns the cell towards the flow
  EXPECT_NEAR(d.volume_rel, 1.0, 0.01);
  RecordProperty("D_over_theory", std::to_string(d.section.D_xy / (6.25 * G)));
}

INSTANTIATE_TEST_SUITE_P(G, SphericalCapsule, ::testing::Values(0.005, 0.01));
