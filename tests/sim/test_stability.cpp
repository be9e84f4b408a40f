// Hard cases that break codes of this kind (short versions; label `stability`). Each run must stay
// finite and pass the watchdog at every output, keep its volume within 1% and (for C >= 10) its
// area within 2%, and keep every triangle angle above 10 degrees.
//
// The C = 10 cells carry the global area constraint `rbcx check` recommends, kS = ceil(170 G) Es
// (cell.area_modulus), as an RBC membrane is nearly area-incompressible (Ks/Gs ~ 1e4, reference
// notes 5): Skalak's own area modulus at C = 10, Es (1 + 2C)/3 = 7 Es, lets the area grow with
// the load (measured without it: 19% at G = 2.3, 24% at G = 5, 4-5% at G = 0.2 standing across
// the flow or near a wall, all by t* = 1). At C = 100, and at low G, the law alone keeps it.
#include <gtest/gtest.h>

#include "stability_case.hpp"

using stability_test::rbc;
using stability_test::run_case;

TEST(Stability, LargeDeformationAtG2_3) { run_case({"G2.3", rbc("area_modulus = 391", "G = 2.3"), 1.0}); }
TEST(Stability, LargeDeformationAtG5) { run_case({"G5", rbc("area_modulus = 850", "G = 5"), 1.0}); }
TEST(Stability, StandingAcrossTheFlow) { run_case({"theta0_90", rbc("theta0_deg = 90\narea_modulus = 34", "G = 0.2"), 1.0}); }
TEST(Stability, NearlyInextensibleMembraneC100) { run_case({"C100", rbc("C = 100", "G = 0.2"), 1.0}); }
TEST(Stability, TwoPointKernelAtTheCoarsestLevel) {
  run_case({"2-point_level2", rbc("area_modulus = 34", "G = 0.2", "kernel = \"2-point\"", 2), 1.0});
}
TEST(Stability, CellStartedCloseToAWall) { run_case({"near_wall", rbc("y0 = 1.45\narea_modulus = 34", "G = 0.2"), 1.0}); }
TEST(Stability, NoBendingAtLowG) { run_case({"no_bending_G0.001", rbc("", "G = 0.001", "", 2), 0.3}); }
