// Bad solver input is refused with a message that says what is allowed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "lattice/lattice.hpp"

using namespace rbcx::lattice;
using ::testing::HasSubstr;

namespace {
Params ok() {
  Params p;
  p.nx = p.ny = p.nz = 4;
  p.tau = 0.8;
  return p;
}

std::string refusal(const Params& p) {
  try {
    Lattice<double> lat(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(LatticeParams, AcceptsValidInput) { EXPECT_EQ(refusal(ok()), ""); }

TEST(LatticeParams, RefusesTauAtOrBelowOneHalf) {
  for (double tau : {0.5, 0.4, -1.0}) {
    Params p = ok();
    p.tau = tau;
    EXPECT_THAT(refusal(p), HasSubstr("tau must be a finite number > 0.5")) << tau;
  }
}

TEST(LatticeParams, RefusesEmptyGrid) {
  Params p = ok();
  p.ny = 0;
  EXPECT_THAT(refusal(p), HasSubstr("at least 1 cell"));
  EXPECT_THAT(refusal(p), HasSubstr("ny=0"));
}

TEST(LatticeParams, RefusesWallMachAboveLowMachLimit) {
  Params p = ok();
  p.wall_speed = 0.2;  // Ma = 0.2 sqrt(3) = 0.35
  const std::string m = refusal(p);
  EXPECT_THAT(m, HasSubstr("wall Mach number"));
  EXPECT_THAT(m, HasSubstr("|wall_speed| <= 0.173"));
  p.wall_speed = 0.17;  // Ma = 0.294: allowed
  EXPECT_EQ(refusal(p), "");
}

TEST(LatticeParams, RefusesWallSpeedWithoutWalls) {
  Params p = ok();
  p.walls = false;
  p.wall_speed = 0.01;
  EXPECT_THAT(refusal(p), HasSubstr("walls are off"));
}

TEST(LatticeParams, RefusesNonPositiveMagic) {
  Params p = ok();
  p.collision = Collision::trt;
  p.magic = 0.0;
  EXPECT_THAT(refusal(p), HasSubstr("Lambda must be > 0"));
}

TEST(LatticeParams, TrtOddRelaxationTimeFollowsLambda) {
  Params p = ok();
  p.collision = Collision::trt;
  p.tau = 1.0;
  EXPECT_DOUBLE_EQ(tau_minus(p), 0.5 + (3.0 / 16.0) / 0.5);
  p.collision = Collision::bgk;
  EXPECT_DOUBLE_EQ(tau_minus(p), 1.0);
}
