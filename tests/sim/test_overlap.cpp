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

void expect_same_steps(const sim::RunSetup& s, int steps) {
  sim::Simulation overlapped(s), in_sequence(s);
  overlapped.set_schedule(sim::Simulation::Schedule::overlapped);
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
  for (int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    expect_same_steps(setup(threads), 24);
  }
  SCOPED_TRACE("single precision, 2-point kernel");
  expect_same_steps(setup(2, {"domain.precision=\"single\"", "domain.kernel=\"2-point\""}), 24);
}

TEST(Overlap, OneThreadRunsTheStagesInSequence) {
  sim::Simulation one(setup(1));
  EXPECT_FALSE(one.overlapped());
  one.set_schedule(sim::Simulation::Schedule::overlapped);
  EXPECT_FALSE(one.overlapped());
}

// By default the first steps try both schedules in turn and keep one; the run is the same bit
// for bit as one that never overlaps, through the trial and after it.
TEST(Overlap, TheMeasuredScheduleTriesBothAndKeepsOne) {
  const sim::RunSetup s = setup(2);
  sim::Simulation measured(s), in_sequence(s);
  in_sequence.set_schedule(sim::Simulation::Schedule::in_sequence);
  int overlapped_steps = 0;
  for (int k = 0; k < 100; ++k) {
    if (k < 80) overlapped_steps += measured.overlapped();
    measured.step();
    in_sequence.step();
  }
  EXPECT_EQ(overlapped_steps, 32);  // four batches of eight of the 64 measured steps
  const bool kept = measured.overlapped();
  measured.step();
  EXPECT_EQ(measured.overlapped(), kept);  // decided: no more switching
  in_sequence.step();
  EXPECT_TRUE((measured.positions().array() == in_sequence.positions().array()).all());
  EXPECT_TRUE(measured.save().populations == in_sequence.save().populations);
}

