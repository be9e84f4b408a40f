// domain.precision = "single": the populations and force field in float, the rest in double.
// The coupled run follows the double one closely (the lattice alone: 1.8e-6 of U after 2000
// steps, tests/lattice/test_precision.cpp), and its state survives a checkpoint exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scene/scene.hpp"
#include "sim/simulation.hpp"

using namespace rbcx;

namespace {
sim::RunSetup capsule(const std::string& precision) {
  return scene::run_setup(scene::parse("[cell]\nshape = \"sphere\"\nC = 1\nmesh_level = 2\n[flow]\nG = 0.01\n"
                                       "[domain]\nbox = 5\nresolution = 4\nprecision = \"" + precision + "\"\n",
                                       "t.toml"));
}
}  // namespace

TEST(SinglePrecision, CoupledRunFollowsTheDoubleOne) {
  sim::Simulation d(capsule("double")), f(capsule("single"));
  EXPECT_FALSE(d.setup().single);
  EXPECT_TRUE(f.setup().single);
  d.run_to(0.3);
  f.run_to(0.3);
  ASSERT_EQ(d.steps(), f.steps());
  const double Dd = d.diagnostics().section.D_xy, Df = f.diagnostics().section.D_xy;
  EXPECT_GT(Dd, 0.01);                            // it has deformed ...
  EXPECT_LT(std::abs(Df - Dd), 1e-4 * Dd);        // ... the same in both precisions
  EXPECT_NE(Df, Dd);                              // (and the float path was really taken)
  EXPECT_LT((d.positions() - f.positions()).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(SinglePrecision, StateRoundTripIsExact) {
  sim::Simulation a(capsule("single"));
  a.run(30);
  const sim::SavedState s = a.save();
  a.run(20);
  sim::Simulation b(capsule("single"));
  b.restore(s);
  b.run(20);
  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_TRUE(a.positions() == b.positions());
  EXPECT_THROW(scene::parse("[domain]\nprecision = \"half\"\n", "t.toml"), scene::SceneError);
}
