// Regime detection on motions physics allows, whose answers are known: Jeffery's orbit of the
// disc's aspect ratio, a membrane that tank-treads no faster than gammadot / 2 (a sphere's rate),
// and an RBC's swinging at half the tank-treading period with a stick-slip marker.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "sim/regime.hpp"

using namespace rbcx::sim;

namespace {
double wrap(double a, double p) { return a - p * std::round(a / p); }

struct Motion3 {
  std::vector<double> t, theta, marker, D;
};

// Jeffery (1922): an oblate spheroid of axis ratio r in u = y turns with
// tan(phi) = r tan(t / (r + 1/r)), period T = 2 pi (r + 1/r); its section's D oscillates.
Motion3 jeffery(double r, double t_end) {
  const double k = r + 1.0 / r;
  Motion3 m;
  for (int i = 0; 0.02 * i <= t_end; ++i) {
    const double ti = 0.02 * i, phase = ti / k;
    const double phi = std::atan2(r * std::sin(phase), std::cos(phase)) + 2.0 * M_PI * std::round(phase / (2.0 * M_PI));
    const double angle = 90.0 - phi * 180.0 / M_PI;  // the inclination falls as the axis turns
    m.t.push_back(ti);
    m.theta.push_back(wrap(angle, 180.0));
    m.marker.push_back(wrap(angle, 360.0));  // the marker turns with the body
    m.D.push_back(0.4 + 0.1 * std::cos(2.0 * phase));
  }
  return m;
}

// Swinging: the marker creeps round in a stick-slip way once per T_tt, the inclination and D
// oscillate at twice that frequency (Abkarian et al. 2007), as measured at G = 1 (issue 15).
Motion3 swinging(double T_tt, double mean, double amplitude, double t_end) {
  Motion3 m;
  for (int i = 0; 0.02 * i <= t_end; ++i) {
    const double ti = 0.02 * i, w = 2.0 * M_PI / T_tt;
    m.t.push_back(ti);
    m.marker.push_back(wrap(-360.0 / T_tt * (ti - 0.8 * std::sin(w * ti) / w), 360.0));
    m.theta.push_back(mean + amplitude * std::sin(2.0 * w * ti) + 8.0 * std::exp(-ti / 3.0));
    m.D.push_back(0.35 + 0.02 * std::cos(2.0 * w * ti));
  }
  return m;
}

// A capsule: the membrane at gammadot / 2 (a sphere's rate), period 4 pi, for 30 t*; theta
// steady at 25 deg but for the section's small wobble as nodes pass.
Motion3 capsule_tank_treading() {
  Motion3 m;
  for (int i = 0; 0.02 * i <= 30.0; ++i) {
    const double ti = 0.02 * i;
    m.t.push_back(ti);
    m.marker.push_back(wrap(-0.5 * ti * 180.0 / M_PI, 360.0));
    m.theta.push_back(25.0 + 0.1 * std::sin(40.0 * ti));
    m.D.push_back(0.2);
  }
  return m;
}

Regime classify(const Motion3& m) { return rbcx::sim::classify(m.t, m.theta, m.marker, m.D); }
}  // namespace

TEST(Regime, JefferyTumblingGivesItsPeriod) {
  // The Evans-Fung disc's thickness / diameter 0.328: T = 21.2 t*.
  const double r = 0.328, T = 2.0 * M_PI * (r + 1.0 / r);
  for (double t_end : {1.6 * T, 1.2 * T, 0.7 * T}) {  // a whole turn seen; a half turn only
    const Regime g = classify(jeffery(r, t_end));
    EXPECT_EQ(g.motion, rbcx::sim::Motion::tumbling) << t_end << ": " << g.why;
    EXPECT_NEAR(g.period / T, 1.0, 0.005) << t_end;
    EXPECT_NEAR(g.D_mean, 0.4, 0.01) << t_end;
    EXPECT_NEAR(g.D_amplitude, 0.1, 0.002) << t_end;
  }
}

TEST(Regime, ShortTumblingSaysHowMuchLongerItNeeds) {
  const double r = 0.328, T = 2.0 * M_PI * (r + 1.0 / r);
  const Regime g = classify(jeffery(r, 0.3 * T));
  EXPECT_EQ(g.motion, rbcx::sim::Motion::undetermined);
  EXPECT_GT(g.needs_t, 0.0);
  EXPECT_FALSE(g.why.empty());
  // The estimate must be enough for the classifier to answer when the run is that long.
  const Regime later = classify(jeffery(r, 0.3 * T + g.needs_t));
  EXPECT_EQ(later.motion, rbcx::sim::Motion::tumbling) << g.why << ", needs " << g.needs_t;
}

TEST(Regime, SwingingGivesPeriodAmplitudeMeanAndTankTreading) {
  const Regime g = classify(swinging(28.0, 17.0, 2.0, 60.0));
  EXPECT_EQ(g.motion, rbcx::sim::Motion::swinging);
  EXPECT_NEAR(g.tank_treading_period, 28.0, 0.05);
  EXPECT_NEAR(g.period, 14.0, 0.05);
  EXPECT_NEAR(g.period / g.tank_treading_period, 0.5, 0.005);
  EXPECT_NEAR(g.amplitude_deg, 2.0, 0.02);
  EXPECT_NEAR(g.mean_deg, 17.0, 0.05);
  EXPECT_NEAR(g.D_mean, 0.35, 0.002);
  EXPECT_NEAR(g.D_amplitude, 0.02, 0.001);
}

TEST(Regime, ShortSwingingIsUndeterminedAndSaysHowMuchLonger) {
  const Regime g = classify(swinging(28.0, 17.0, 2.0, 20.0));
  EXPECT_EQ(g.motion, rbcx::sim::Motion::undetermined);
  EXPECT_GT(g.needs_t, 0.0);
  EXPECT_NE(g.why.find("marker"), std::string::npos) << g.why;
  // Following the advice, twice at most (the stick-slip marker's rate varies), answers.
  double t_end = 20.0;
  Regime later = g;
  for (int k = 0; k < 2 && later.motion == rbcx::sim::Motion::undetermined; ++k) {
    t_end += later.needs_t;
    later = classify(swinging(28.0, 17.0, 2.0, t_end));
  }
  EXPECT_EQ(later.motion, rbcx::sim::Motion::swinging) << later.why << " at t* = " << t_end;
}

TEST(Regime, SteadyInclinationWithTheMembraneGoingRoundIsTankTreading) {
  const Motion3 m = capsule_tank_treading();
  const Regime g = classify(m);
  EXPECT_EQ(g.motion, rbcx::sim::Motion::tank_treading);
  EXPECT_NEAR(g.tank_treading_period, 4.0 * M_PI, 0.05);
  EXPECT_NEAR(g.mean_deg, 25.0, 0.05);
  EXPECT_EQ(g.period, 0.0);
}

TEST(Regime, TooFewSamplesAreUndetermined) {
  const Regime g = rbcx::sim::classify({0, 1}, {1, 2}, {1, 2}, {0, 0});
  EXPECT_EQ(g.motion, rbcx::sim::Motion::undetermined);
  EXPECT_FALSE(g.why.empty());
}

// With the marker off (its angle not measured: NaN) a tumble is still seen; tank-treading
// cannot be, and the classifier says why instead of guessing.
TEST(Regime, WithoutTheMarkerOnlyATumbleIsSeen) {
  Motion3 tumble = jeffery(0.5, 60.0), steady = swinging(28.0, 17.0, 2.0, 60.0);
  for (Motion3* m : {&tumble, &steady})
    for (double& a : m->marker) a = std::nan("");
  EXPECT_EQ(classify(tumble).motion, rbcx::sim::Motion::tumbling);
  const Regime g = classify(steady);
  EXPECT_EQ(g.motion, rbcx::sim::Motion::undetermined);
  EXPECT_THAT(g.why, ::testing::HasSubstr("the marker is off"));
}

// Near the transition a cell may flip once from its initial angle and then tank-tread: the
// axis's one early half turn is not a tumble when over the second half it stays within a quarter
// turn while the marker goes round (level-3 runs at G = 0.055, 0.06: issue 15).
TEST(Regime, OneEarlyFlipThenTankTreadingIsNotATumble) {
  Motion3 m = swinging(20.0, 17.0, 2.0, 60.0);
  for (std::size_t i = 0; i < m.t.size(); ++i) {
    const double s = std::min(1.0, m.t[i] / 5.0);
    m.theta[i] = wrap(m.theta[i] + 180.0 * (1.0 - s * s * (3.0 - 2.0 * s)), 180.0);
  }
  const Regime g = classify(m);
  EXPECT_EQ(g.motion, rbcx::sim::Motion::swinging) << rbcx::sim::describe(g);
  EXPECT_NEAR(g.mean_deg, 17.0, 1.0);
  // A real tumble's marker turns with its axis, so the same rule leaves it a tumble.
  EXPECT_EQ(classify(jeffery(0.328, 60.0)).motion, rbcx::sim::Motion::tumbling);
}

// Cycle by cycle: a tumble whose D swings more every turn (a(t) grows by a fifth of its start
// per turn) gives one cycle per whole 360 deg turn, each a Jeffery period long, counted back
// from the end, and each cycle's D amplitude follows a(t) over that turn; the classifier's
// one-period numbers are its last cycle's.
TEST(Regime, CyclesAreTheWholeTurnsWithTheirOwnPeriodAndAmplitude) {
  const double r = 0.4, T = 2.0 * M_PI * (r + 1.0 / r), t_end = 3.6 * T;
  Motion3 m = jeffery(r, t_end);
  const auto a = [&](double ti) { return 0.05 * (1.0 + 0.2 * ti / T); };
  for (std::size_t i = 0; i < m.t.size(); ++i) m.D[i] = 0.4 + a(m.t[i]) * std::cos(2.0 * m.t[i] / (r + 1.0 / r));
  const Regime g = classify(m);
  ASSERT_EQ(g.motion, rbcx::sim::Motion::tumbling);
  ASSERT_EQ(g.cycles.size(), 3u) << rbcx::sim::describe_cycles(g);
  for (std::size_t k = 0; k < g.cycles.size(); ++k) {
    const rbcx::sim::Cycle& c = g.cycles[k];
    EXPECT_NEAR(c.period / T, 1.0, 0.005) << k;
    EXPECT_NEAR(c.t_start + c.period, k + 1 < g.cycles.size() ? g.cycles[k + 1].t_start : m.t.back(), 1e-9) << k;
    // Within a turn a(t) changes by a fifth of a(0); its half range lies between the turn's
    // smallest and largest a.
    EXPECT_GT(c.D_amplitude, a(c.t_start) - 1e-3) << k;
    EXPECT_LT(c.D_amplitude, a(c.t_start + c.period) + 1e-3) << k;
    EXPECT_NEAR(c.D_mean, 0.4, 0.005) << k;
    if (k > 0) {
      EXPECT_GT(c.D_amplitude, g.cycles[k - 1].D_amplitude) << k;
    }
  }
  EXPECT_DOUBLE_EQ(g.cycles.back().period, g.period);
  EXPECT_DOUBLE_EQ(g.cycles.back().D_amplitude, g.D_amplitude);
  EXPECT_THAT(rbcx::sim::describe_cycles(g), ::testing::HasSubstr("3 cycles"));
}

// Swinging: the cycles are the inclination's oscillations the period is measured over, each
// with the swing's half peak-to-peak; tank-treading: the marker's turns; undetermined: none.
TEST(Regime, SwingingAndTankTreadingCyclesAndNoneWhenUndetermined) {
  const Regime s = classify(swinging(28.0, 17.0, 2.0, 60.0));
  ASSERT_EQ(s.motion, rbcx::sim::Motion::swinging);
  ASSERT_GE(s.cycles.size(), 1u);
  double sum = 0;
  for (const rbcx::sim::Cycle& c : s.cycles) {
    EXPECT_NEAR(c.period, 14.0, 0.05);
    EXPECT_NEAR(c.inclination_amplitude_deg, 2.0, 0.05);
    EXPECT_NEAR(c.D_amplitude, 0.02, 0.001);
    sum += c.period;
  }
  EXPECT_NEAR(sum / static_cast<double>(s.cycles.size()), s.period, 1e-9);

  const Motion3 m = capsule_tank_treading();
  const Regime tt = classify(m);
  ASSERT_EQ(tt.motion, rbcx::sim::Motion::tank_treading);
  ASSERT_EQ(tt.cycles.size(), 2u);  // 30 t* at 4 pi a turn
  for (const rbcx::sim::Cycle& c : tt.cycles) {
    EXPECT_NEAR(c.period, 4.0 * M_PI, 0.05);
    EXPECT_NEAR(c.inclination_amplitude_deg, 0.1, 0.01);
  }
  EXPECT_TRUE(classify(swinging(28.0, 17.0, 2.0, 20.0)).cycles.empty());
  EXPECT_TRUE(rbcx::sim::describe_cycles(classify(swinging(28.0, 17.0, 2.0, 20.0))).empty());
}
