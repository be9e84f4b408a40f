// Regime detection on series whose answer is known.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/regime.hpp"

using namespace rbcx::sim;

namespace {
double wrap(double a, double p) { return a - p * std::round(a / p); }
}  // namespace

TEST(Regime, JefferyTumblingGivesItsHalfPeriod) {
  // tan(phi) = r tan(t / (r + 1/r)) for r = 0.5: a half turn takes pi (r + 1/r) = 7.85.
  const double r = 0.5, k = r + 1.0 / r;
  std::vector<double> t, th, mk;
  for (int i = 0; i <= 4000; ++i) {
    const double ti = 0.01 * i;
    const double phase = ti / k;  // unwrapped rotation angle of the orbit
    const double phi = std::atan2(r * std::sin(phase), std::cos(phase)) + M_PI * std::round(phase / M_PI);
    const double angle = 90.0 - phi * 180.0 / M_PI;  // inclination falls as the axis turns
    t.push_back(ti);
    th.push_back(wrap(angle, 180.0));
    mk.push_back(wrap(angle, 360.0));  // the marker turns with the body
  }
  const Regime g = classify(t, th, mk);
  EXPECT_EQ(g.motion, Motion::tumbling);
  EXPECT_NEAR(g.period, M_PI * k, 0.02);
}

TEST(Regime, SwingingGivesPeriodAmplitudeAndMean) {
  std::vector<double> t, th, mk;
  for (int i = 0; i <= 3000; ++i) {
    const double ti = 0.01 * i;
    t.push_back(ti);
    th.push_back(12.0 + 5.0 * std::sin(2.0 * M_PI * ti / 3.0));
    mk.push_back(wrap(-100.0 * ti, 360.0));  // the membrane goes round
  }
  const Regime g = classify(t, th, mk);
  EXPECT_EQ(g.motion, Motion::swinging);
  EXPECT_NEAR(g.period, 3.0, 0.01);
  EXPECT_NEAR(g.amplitude_deg, 5.0, 0.01);
  EXPECT_NEAR(g.mean_deg, 12.0, 0.05);
}

TEST(Regime, TooShortOrSteadyIsUndetermined) {
  std::vector<double> t, th, mk;
  for (int i = 0; i < 100; ++i) {
    t.push_back(0.01 * i);
    th.push_back(20.0);
    mk.push_back(20.0);
  }
  EXPECT_EQ(classify(t, th, mk).motion, Motion::undetermined);
  EXPECT_EQ(classify({0, 1}, {1, 2}, {1, 2}).motion, Motion::undetermined);
}
