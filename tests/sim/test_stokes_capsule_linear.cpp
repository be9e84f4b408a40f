// The Stokes boundary-integral capsule in its linear regime (stokes_capsule.hpp; the exact
// Stokes checks are in test_stokes_capsule.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/diagnostics.hpp"
#include "stokes_capsule.hpp"

using namespace rbcx;
using rbcx::stokes::StokesCapsule;
using rbcx::stokes::unit_sphere;

// With no load the nodes move with the undisturbed shear exactly; a stiff membrane (G = 0.01) keeps
// D at the linear theory's 6.25 G (notes 1.1; +-10%, the notes' tolerance) once it is steady
// (t* = 1.25, as the lattice's capsule validation).
TEST(StokesCapsule, LinearRegimeOfTheSkalakSphere) {
  const membrane::Mesh m = unit_sphere(3);
  const double G = 0.01;
  StokesCapsule bi(m, membrane::Skalak{1.0 / G, 1.0});
  const membrane::Points u0 = bi.velocity(m.nodes, membrane::Points::Zero(3, m.size()));
  EXPECT_LT((u0.row(0) - m.nodes.row(1)).cwiseAbs().maxCoeff(), 1e-15);
  // Stable below dt ~ G h: h = 0.15 at level 3.
  while (bi.time() < 1.25 - 1e-9) bi.step(0.001);
  const double D = sim::inertia_ellipsoid(bi.positions(), bi.triangles()).D_xy;
  RecordProperty("D", std::to_string(D));
  EXPECT_NEAR(D / (6.25 * G), 1.0, 0.10);
}
