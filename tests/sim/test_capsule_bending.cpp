// Validation of the bending force (reference notes 1.4): neo-Hookean capsule, Ca = G = 0.05,
// kappa / (Es a^2) = 0.0375, no reference curvature. Published steady D: 0.1334 to 0.164 (six
// sources); linear theory with Helfrich bending: 0.140. Tolerance: the published band (the notes'
// +-12% spread). Measured here at R = 8: 0.141 (and 0.202 with the other, cylinder, calibration
// of the dihedral modulus, which this test exists to rule out).
#include <gtest/gtest.h>

#include "capsule_setup.hpp"

using namespace rbcx;

TEST(BendingCapsule, SteadyDeformationIsInThePublishedBand) {
  sim::Simulation run(validation::sphere_capsule(0.05, "neo-hookean", 0.0375));
  run.run_to(2.0);  // steady by t* = 1 with bending (measured 0.1386, 0.1393, 0.1411 at 1, 2, 3)
  const sim::Diagnostics d = run.diagnostics();
  EXPECT_GE(d.section.D_xy, 0.1334);
  EXPECT_LE(d.section.D_xy, 0.164);
  EXPECT_NEAR(d.volume_rel, 1.0, 0.01);
  RecordProperty("D_xy", std::to_string(d.section.D_xy));
}
