// The long hard cases (label `long`, not in CI: `ctest -L long`, about 10 minutes on 2 cores).
// Same checks as the short suite (stability_case.hpp), on the cases that need many steps or many
// nodes: a stiff membrane at G = 0.0005 over a whole flip (22 000 steps per t*), and the finest
// mesh, level 5 (10242 nodes on a 134^3 lattice).
#include <gtest/gtest.h>

#include <cmath>

#include "stability_case.hpp"

using stability_test::rbc;
using stability_test::run_case;

// At G = 0.0005 the cell tumbles nearly as a rigid disc: Jeffery's period for an aspect ratio
// of about 0.35 is ~20 t*, so the inclination has turned through a whole flip (180 deg) well
// before t* = 14.
TEST(StabilityLong, StiffMembraneOverAFullFlipAtG0_0005) {
  stability_test::Seen seen;
  run_case({"G0.0005_flip", rbc("", "G = 0.0005"), 14.0}, &seen);
  std::printf("inclination turned %.1f deg\n", seen.theta_turn_deg);
  EXPECT_LT(seen.theta_turn_deg, -180.0);  // clockwise, with the shear's vorticity
}

TEST(StabilityLong, FinestMeshLevel5) {
  run_case({"level5", rbc("area_modulus = 34", "G = 0.2", "", 5), 0.5});
}
