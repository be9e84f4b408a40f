// Validation: an initially spherical neo-Hookean capsule at Ca = G = 0.05 (reference notes 1.2):
// steady D between the published values (Ramanujan & Pozrikidis 1998: 0.261-0.264; Doddi &
// Bagchi 2008: 0.279; a front-tracking code: 0.263), their spread widened by 5% as the issue
// asks: [0.248, 0.293]. Measured here at R = 8: 0.284 at t* = 3, 0.286 at t* = 4 (the IB
// kernel's effective radius puts D ~5% above the converged value at this resolution).
#include <gtest/gtest.h>

#include "capsule_setup.hpp"

using namespace rbcx;

TEST(NeoHookeanCapsule, SteadyDeformationAtCa005IsInThePublishedBand) {
  sim::Simulation run(validation::sphere_capsule(0.05, "neo-hookean"));
  run.run_to(3.0);  // steady within 1% by t* = 3 (measured: 0.2844 at 3, 0.2862 at 4)
  const sim::Diagnostics d = run.diagnostics();
  EXPECT_GE(d.section.D_xy, 0.261 * 0.95);
  EXPECT_LE(d.section.D_xy, 0.279 * 1.05);
  // Inclination: 30.3 deg in the front-tracking reference (one source, no spread given).
  EXPECT_NEAR(d.section.theta_deg, 30.3, 3.0);
  EXPECT_NEAR(d.volume_rel, 1.0, 0.01);
  RecordProperty("D_xy", std::to_string(d.section.D_xy));
}
