// The one run loop: outputs at the first step that reaches each output time, a row at t_end, a
// stopped run that resumes to the same rows, the solver-thread session on the same cadence, a
// blow-up that ends the run with the watchdog's reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "run/runner.hpp"
#include "run/session.hpp"
#include "scene/scene.hpp"
#include "tiny_scene.hpp"

using namespace rbcx;
namespace fs = std::filesystem;

namespace {


// Everything an output row holds that the results file writes, and when it came.
struct Row {
  long steps;
  double t, D, theta, marker, volume;
  bool snapshot;
  bool operator==(const Row& o) const {
    return steps == o.steps && t == o.t && D == o.D && theta == o.theta && marker == o.marker && volume == o.volume &&
           snapshot == o.snapshot;
  }
};

struct Rows : run::Observer {
  std::vector<Row> rows;
  int begins = 0, ends = 0;
  run::Outcome last;
  void begin(const run::Runner&) override { ++begins; }
  void output(const run::Runner& r, const sim::Diagnostics& d, bool snap) override {
    rows.push_back({r.simulation().steps(), d.t_star, d.section.D_xy, d.section.theta_deg, d.marker_angle_deg,
                    d.volume_rel, snap});
  }
  void end(const run::Runner&, const run::Outcome& o) override {
    ++ends;
    last = o;
  }
};

// The scene is read at once, so its folder goes with this call.
scene::Scene tiny(const char* dir, std::vector<std::string> sets = {}) {
  const fixtures::ScratchDir scratch(dir);
  return scene::load(fixtures::write_tiny_scene(scratch.path()), sets);
}

}  // namespace

// Each output comes after the first step whose t* reaches k * output_every (not a step later,
// not a step early), snapshots at their own multiples, and t_end gets its row off the cadence.
TEST(Runner, OutputsFallAtTheFirstStepReachingTheirTime) {
  const scene::Scene sc = tiny("rbcx_runner_cadence", {"run.t_end=0.55"});
  run::Runner r(sc);
  Rows rows;
  r.observe(rows);
  r.begin();
  const run::Outcome o = r.run_until(r.end_steps());
  r.end(o);
  EXPECT_EQ(o.end, run::End::done);
  const double dt = 1.0 / r.simulation().units().steps_per_tstar;
  ASSERT_EQ(rows.rows.size(), 7u);  // t* = 0, 0.1, ..., 0.5 and t_end = 0.55
  for (std::size_t k = 0; k < 6; ++k) {
    const Row& w = rows.rows[k];
    EXPECT_GE(w.t, 0.1 * k - 1e-12) << k;
    EXPECT_LT(w.t - dt, 0.1 * k) << k;
    EXPECT_EQ(w.snapshot, k == 0 || k == 3 || k == 5) << k;  // snapshot_every 0.25: at 0, 0.3, 0.5
  }
  EXPECT_GE(rows.rows.back().t, 0.55 - 1e-12);
  EXPECT_EQ(rows.rows.back().steps, r.end_steps());
  EXPECT_EQ(r.samples(), 7);
  EXPECT_EQ(r.snapshots(), 3);
  EXPECT_EQ(rows.begins, 1);
  EXPECT_EQ(rows.ends, 1);
}

// Stopping at --until and resuming from the state and counts gives the rows of one run, bit for
// bit, and the regime over the whole series.
TEST(Runner, AStoppedRunResumesToTheSameRows) {
  const scene::Scene sc = tiny("rbcx_runner_resume");
  run::Runner whole(sc);
  Rows all;
  whole.observe(all);
  whole.begin();
  whole.end(whole.run_until(whole.end_steps()));

  run::Runner first(sc);
  Rows part1;
  first.observe(part1);
  first.begin();
  const run::Outcome o1 = first.run_until(first.steps_at(0.23));
  EXPECT_EQ(o1.end, run::End::until);
  const sim::SavedState st = first.simulation().save();
  run::Runner second(sc);
  Rows part2;
  second.observe(part2);
  second.resume(st, first.samples(), first.snapshots(), first.series());
  second.begin();
  EXPECT_EQ(second.run_until(second.end_steps()).end, run::End::done);

  std::vector<Row> joined = part1.rows;
  joined.insert(joined.end(), part2.rows.begin(), part2.rows.end());
  ASSERT_EQ(joined.size(), all.rows.size());
  for (std::size_t k = 0; k < joined.size(); ++k) EXPECT_TRUE(joined[k] == all.rows[k]) << "row " << k;
  EXPECT_EQ(second.series().t, whole.series().t);
  EXPECT_EQ(second.series().D, whole.series().D);
}

// `rbcx play`'s solver thread runs the same loop: the same rows at the same steps as a Runner
// driven straight through (as `rbcx run` does).
TEST(Runner, TheSessionOutputsTheSameRowsAsTheRunner) {
  const fixtures::ScratchDir scratch("rbcx_runner_session");
  const std::string path = fixtures::write_tiny_scene(scratch.path());
  const scene::Scene sc = scene::load(path, {});
  run::Runner direct(sc);
  Rows straight;
  direct.observe(straight);
  direct.begin();
  direct.run_until(direct.end_steps());

  Rows threaded;
  run::SessionOptions so;
  so.frame_every = 0.07;
  so.observers.push_back(&threaded);
  run::Session s(path, {}, so);
  s.start();
  run::Frame f;
  while (s.next(f)) ASSERT_TRUE(f.error.empty()) << f.error;
  s.stop();
  // The session ends at t_end without the off-cadence row (t_end = 0.5 is on the cadence here).
  ASSERT_EQ(threaded.rows.size(), straight.rows.size());
  for (std::size_t k = 0; k < straight.rows.size(); ++k)
    EXPECT_TRUE(threaded.rows[k] == straight.rows[k]) << "row " << k;
  EXPECT_EQ(threaded.ends, 1);
}

// After a live G change the outputs stay on their times: each after the first step reaching it.
TEST(Runner, ALiveChangeKeepsTheOutputTimes) {
  const scene::Scene sc = tiny("rbcx_runner_retune");
  run::Runner r(sc);
  Rows rows;
  r.observe(rows);
  r.begin();
  r.run_until(r.steps_at(0.17));
  // Re "auto" below its ceiling: the shear rate follows G and doubles.
  const scene::Scene faster = tiny("rbcx_runner_retune", {"flow.G=0.002"});
  const double dt0 = 1.0 / r.simulation().units().steps_per_tstar;
  r.retune(faster);
  const double dt1 = 1.0 / r.simulation().units().steps_per_tstar;
  EXPECT_NEAR(dt1 / dt0, 2.0, 1e-9);
  r.run_until(r.end_steps());
  ASSERT_EQ(rows.rows.size(), 6u);
  for (std::size_t k = 0; k < rows.rows.size(); ++k) {
    EXPECT_GE(rows.rows[k].t, 0.1 * k - 1e-12) << k;
    EXPECT_LT(rows.rows[k].t - (k > 1 ? dt1 : dt0), 0.1 * k) << k;
  }
}

// The regime is the motion at one G: a live change of G starts its samples afresh, a change
// that leaves the dynamics alone (the stored slices) does not.
TEST(Runner, TheRegimeIsClassifiedSinceTheLastChangeOfTheDynamics) {
  const scene::Scene sc = tiny("rbcx_runner_regime", {"run.t_end=0.6"});
  run::Runner r(sc);
  r.begin();
  r.run_until(r.steps_at(0.2));
  r.retune(tiny("rbcx_runner_regime", {"run.t_end=0.6", "effects.disable=[\"flow_field\"]"}));
  EXPECT_EQ(r.regime_since(), 0.0);
  r.run_until(r.steps_at(0.3));
  r.retune(tiny("rbcx_runner_regime", {"run.t_end=0.6", "flow.G=0.002"}));
  const double since = r.simulation().t_star();
  EXPECT_GE(since, 0.3 - 1e-12);
  EXPECT_EQ(r.regime_since(), since);
  r.run_until(r.end_steps());
  const sim::Regime g = r.regime();
  EXPECT_EQ(g.since_t, since);
  // What it classified: only the samples since the change (a few, so too few to tell).
  const std::vector<double>& t = r.series().t;
  const long after = std::count_if(t.begin(), t.end(), [&](double x) { return x >= since - 1e-9; });
  EXPECT_LT(after, static_cast<long>(t.size()));
  EXPECT_EQ(g.why, std::to_string(after) + " samples are too few");
  EXPECT_THAT(sim::describe(g), ::testing::HasSubstr("since the live change at t* = 0.3"));
}

// A run that blows up ends as failed with the watchdog's reason, and its observers are told.
TEST(Runner, ABlowUpEndsTheRunWithTheReason) {
  // The shear rate of G = 0.001 ("auto" Re) with a disc's membrane 500 times stiffer:
  // Es dt/(mu dx) = 250, far above the explicit coupling's limit (0.5; 25 still ran here).
  const scene::Scene sc =
      tiny("rbcx_runner_blowup", {"flow.G=0.000002", "flow.Re=0.009", "run.t_end=1", "cell.shape=\"biconcave\""});
  run::Runner r(sc);
  Rows rows;
  r.observe(rows);
  r.begin();
  const run::Outcome o = r.run_until(r.end_steps());
  r.end(o);
  EXPECT_EQ(o.end, run::End::failed);
  EXPECT_FALSE(o.reason.empty());
  EXPECT_LT(r.simulation().steps(), r.end_steps());
  EXPECT_EQ(rows.last.end, run::End::failed);
  for (const Row& w : rows.rows) EXPECT_TRUE(std::isfinite(w.D));
}
