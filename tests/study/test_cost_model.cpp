// The cost model (sim/cost.hpp), fitted the way `rbcx study cost` fits it, predicts the time per
// step of runs it was not fitted on within 30% (issue: "its predictions are tested against
// measured runs"). It is a comparison of times, not a timing: fit and check runs are measured in
// the same process, interleaved round by round, and each keeps its best round, so a slow minute
// of a shared machine slows fit and check alike instead of one of them (measured one after the
// other, a CI run once saw every check run 35-44% slower than the fit's). RUN_SERIAL: another
// process on the same cores would change the times it compares.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "sim/simulation.hpp"
#include "study/cost_fit.hpp"

using namespace rbcx;

namespace {
// One run of the ladder: a spherical capsule at `level` on its matched lattice (mean mesh edge
// = dx, as the study's ladder has it) in a box of `box` R, with the given kernel.
struct LadderRun {
  std::unique_ptr<sim::Simulation> sim;
  double best = 1e30;  // seconds per step, best round so far
  study::Measurement measurement() const {
    const double cells = std::pow(static_cast<double>(sim->units().n), 3);
    const int points = sim::kernel_points(coupling::width(sim->setup().kernel));
    return {cells, static_cast<double>(sim->cell().mesh.size()), points, best};
  }
};

LadderRun make_run(int level, double box, const char* kernel) {
  const std::string toml = "[cell]\nshape = \"sphere\"\nC = 1\nmesh_level = " + std::to_string(level) +
                           "\n[flow]\nG = 0.01\n[domain]\nbox = " + std::to_string(box) + "\nkernel = \"" + kernel + "\"\n";
  LadderRun r{std::make_unique<sim::Simulation>(scene::run_setup(scene::parse(toml, "cost"))), 1e30};
  r.sim->run(10);  // first touch, caches
  return r;
}

// One round: every run steps for at least 0.1 s in turn; each keeps its fastest round.
void measure_round(std::vector<LadderRun>& runs) {
  using clock = std::chrono::steady_clock;
  for (LadderRun& r : runs) {
    long n = 0;
    double sec = 0;
    const auto t0 = clock::now();
    while (sec < 0.1 || n < 5) {
      r.sim->run(5);
      n += 5;
      sec = std::chrono::duration<double>(clock::now() - t0).count();
    }
    r.best = std::min(r.best, sec / static_cast<double>(n));
  }
}
}  // namespace

TEST(CostModel, PredictsRunsItWasNotFittedOnWithin30Percent) {
  // Fitted on a ladder of matched meshes in two box sizes (lattice-heavy and membrane-heavy
  // runs) with two kernels (first six); it predicts runs in between: other boxes, the third
  // kernel (last four).
  std::vector<LadderRun> runs;
  runs.push_back(make_run(2, 10, "4-point"));  // 33^3 cells, 162 nodes
  runs.push_back(make_run(3, 10, "4-point"));  // 66^3, 642
  runs.push_back(make_run(3, 10, "2-point"));
  runs.push_back(make_run(3, 5, "4-point"));   // 33^3, 642
  runs.push_back(make_run(4, 5, "4-point"));   // 66^3, 2562
  runs.push_back(make_run(4, 5, "2-point"));
  const std::size_t n_fit = runs.size();
  runs.push_back(make_run(3, 7.5, "3-point"));  // 50^3, 642
  runs.push_back(make_run(3, 7.5, "2-point"));
  runs.push_back(make_run(4, 4, "3-point"));    // 53^3, 2562
  runs.push_back(make_run(2, 14, "4-point"));   // 46^3, 162
  for (int k = 0; k < 4; ++k) measure_round(runs);

  std::vector<study::Measurement> fit_runs;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const study::Measurement m = runs[i].measurement();
    std::printf("%s %.3g cells, %.0f nodes, %d points: %.3g ms/step\n", i < n_fit ? "fit  " : "check", m.cells,
                m.nodes, m.kernel_points, 1e3 * m.seconds_per_step);
    if (i < n_fit) fit_runs.push_back(m);
  }
  const sim::CostModel model = study::fit_cost(fit_runs);
  std::printf("fit: %.3g s per cell, %.3g + %.3g x points s per node\n", model.per_cell, model.per_node,
              model.per_node_point);
  for (std::size_t i = n_fit; i < runs.size(); ++i) {
    const study::Measurement m = runs[i].measurement();
    const double e = study::prediction_error(model, m);
    std::printf("  %.3g cells, %.0f nodes, %d points: predicted %+.0f%%\n", m.cells, m.nodes, m.kernel_points, 100 * e);
    EXPECT_LT(std::abs(e), 0.30) << m.cells << " cells, " << m.nodes << " nodes, " << m.kernel_points << " points";
  }
}
