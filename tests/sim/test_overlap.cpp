// With two or more threads the coupled step can compute the membrane's forces and spread them on
// one thread while the others relax the lattice rows the force leaves at zero (issue 19): the
// same step, bit for bit, as the stages in sequence. Label fast (ASan and UBSan run it), not
// threads: TSan does not see libgomp's barriers and reports every OpenMP hand-over as a race;
// the plane queue the threads share is tested under TSan with std::thread (test_plane_queue.cpp).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "sim/simulation.hpp"

using namespace rbcx;

namespace {

// A small disc with every membrane term on, in shear; `extra` as --set overrides.
sim::RunSetup setup(int threads, const std::vector<std::string>& extra = {}) {
  const char* toml =
      "[cell]\nshape = \"biconcave\"\nmesh_level = 2\nbending = 0.05\narea_modulus = 20\nvolume_modulus = 20\n"
      "theta0_deg = 30\n[flow]\nG = 0.2\n[domain]\nbox = 5\n";
  sim::RunSetup s = scene::run_setup(scene::parse(toml, "t.toml", extra));
  s.threads = threads;
  return s;
}

void expect_same_steps(const sim::RunSetup& s, int steps, sim::Simulation::Schedule how) {
  sim::Simulation overlapped(s), in_sequence(s);
  overlapped.set_schedule(how);
  ASSERT_EQ(overlapped.next_schedule(), how);
  ASSERT_TRUE(overlapped.overlapped());
  in_sequence.set_schedule(sim::Simulation::Schedule::in_sequence);
  ASSERT_FALSE(in_sequence.overlapped());
  for (int k = 0; k < steps; ++k) {
    overlapped.step();
    in_sequence.step();
  }
  EXPECT_TRUE((overlapped.positions().array() == in_sequence.positions().array()).all());
  EXPECT_TRUE((overlapped.velocities().array() == in_sequence.velocities().array()).all());
  const sim::SavedState a = overlapped.save(), b = in_sequence.save();
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.t_star, b.t_star);
  EXPECT_TRUE(a.populations == b.populations);
  // The cell has moved: the comparison is of a step that did something.
  EXPECT_GT((overlapped.positions() - sim::Simulation(s).positions()).lpNorm<Eigen::Infinity>(), 1e-6);
}

}  // namespace

TEST(Overlap, TheForcesBesideTheLatticeGiveTheStepInSequenceBitForBit) {
  using Schedule = sim::Simulation::Schedule;
  for (Schedule how : {Schedule::overlapped, Schedule::pipelined}) {
    SCOPED_TRACE(how == Schedule::overlapped ? "overlapped" : "pipelined");
    for (int threads : {2, 3}) {
      SCOPED_TRACE(threads);
      expect_same_steps(setup(threads), 24, how);
    }
    SCOPED_TRACE("single precision, 2-point kernel");
    expect_same_steps(setup(2, {"domain.precision=\"single\"", "domain.kernel=\"2-point\""}), 24, how);
  }
}

// A blow-up found by the interpolation stops the pipelined step as it stops the sequence: the
// same exception, the same step in it, the same t* afterwards.
TEST(Overlap, APipelinedStepReportsABlowUpAsTheSequenceDoes) {
  // A membrane far too stiff for the explicit coupling (ABlowUpEndsTheRunWithTheReason's case).
  const std::vector<std::string> stiff = {"flow.G=0.000002", "flow.Re=0.009"};
  auto blow_up = [&](sim::Simulation::Schedule how) {
    sim::Simulation run(setup(2, stiff));
    run.set_schedule(how);
    for (int k = 0; k < 200; ++k) {
      try {
        run.step();
      } catch (const sim::Instability& e) {
        return std::make_pair(std::string(e.what()), run.t_star());
      }
    }
    return std::make_pair(std::string("no blow-up"), run.t_star());
  };
  const auto seq = blow_up(sim::Simulation::Schedule::in_sequence);
  ASSERT_NE(seq.first, "no blow-up");
  const auto pipe = blow_up(sim::Simulation::Schedule::pipelined);
  EXPECT_EQ(pipe.first, seq.first);
  EXPECT_EQ(pipe.second, seq.second);
}

TEST(Overlap, OneThreadRunsTheStagesInSequence) {
  sim::Simulation one(setup(1));
  EXPECT_FALSE(one.overlapped());
  one.set_schedule(sim::Simulation::Schedule::overlapped);
  EXPECT_FALSE(one.overlapped());
}

// By default the first steps try the three schedules in turn and keep one; the run is the same
// bit for bit as one that never overlaps, through the trial and after it.
TEST(Overlap, TheMeasuredScheduleTriesAllThreeAndKeepsOne) {
  using Schedule = sim::Simulation::Schedule;
  const sim::RunSetup s = setup(2);
  sim::Simulation measured(s), in_sequence(s);
  in_sequence.set_schedule(Schedule::in_sequence);
  int tried[3] = {0, 0, 0};
  for (int k = 0; k < 150; ++k) {
    if (k < 136) ++tried[static_cast<int>(measured.next_schedule() == Schedule::overlapped) +
                       2 * static_cast<int>(measured.next_schedule() == Schedule::pipelined)];
    measured.step();
    in_sequence.step();
  }
  EXPECT_EQ(tried[0], 16 + 40);  // the warm-up, then five batches of eight of each of the 120 measured steps
  EXPECT_EQ(tried[1], 40);
  EXPECT_EQ(tried[2], 40);
  const Schedule kept = measured.next_schedule();
  EXPECT_NE(kept, Schedule::measure);
  measured.step();
  EXPECT_EQ(measured.next_schedule(), kept);  // decided: no more switching
  in_sequence.step();
  EXPECT_TRUE((measured.positions().array() == in_sequence.positions().array()).all());
  EXPECT_TRUE(measured.save().populations == in_sequence.save().populations);
}


// Threads lent away (live viewers borrow cores, run/core_loan.hpp) change how many threads a step
// runs on and nothing else: a run that lends one or more now and then is the same bit for bit
// as one that never does. A lent step is no trial of the schedules: the trial counts only steps
// on every thread.
TEST(Overlap, LentThreadsLeaveTheStepsAsTheyWereAndPauseTheTrial) {
  using Schedule = sim::Simulation::Schedule;
  const sim::RunSetup s = setup(3);
  sim::Simulation lending(s), never(s);
  never.set_schedule(Schedule::in_sequence);
  const auto threads = [](const sim::Simulation& m) { return m.visit_lattice([](const auto& l) { return l.threads(); }); };
  for (int k = 0; k < 60; ++k) {
    const int lend = k % 3 == 1 ? 1 : k % 5 == 0 ? 5 : 0;  // 5: more than the run has (it keeps one)
    lending.lend_threads(lend);
    lending.step();
    never.step();
    EXPECT_EQ(threads(lending), lend == 0 ? 3 : lend == 1 ? 2 : 1) << "step " << k;
  }
  EXPECT_TRUE((lending.positions().array() == never.positions().array()).all());
  EXPECT_TRUE((lending.velocities().array() == never.velocities().array()).all());
  EXPECT_TRUE(lending.save().populations == never.save().populations);
  EXPECT_GT((lending.positions() - sim::Simulation(s).positions()).lpNorm<Eigen::Infinity>(), 1e-6);

  // The trial (16 warm-up steps, then 120 measured) counts the unlent steps only.
  sim::Simulation measured(s);
  measured.lend_threads(1);
  for (int k = 0; k < 200; ++k) measured.step();
  measured.lend_threads(0);
  int tried_overlapped = 0;
  for (int k = 0; k < 136; ++k) {
    tried_overlapped += measured.next_schedule() != Schedule::in_sequence;
    measured.step();
  }
  EXPECT_EQ(tried_overlapped, 80);  // the whole trial came after the lent steps
  EXPECT_NE(measured.next_schedule(), Schedule::measure);
}
