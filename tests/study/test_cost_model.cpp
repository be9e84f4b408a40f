// The cost model (sim/cost.hpp), fitted the way `rbcx study cost` fits it, predicts the time per
// step of runs it was not fitted on within 30% (issue: "its predictions are tested against
// measured runs"). Fit and check are measured in the same process on the same machine, so the
// test holds wherever it runs; it runs alone (RUN_SERIAL), since another process on the same
// cores would change the times it compares.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "scene/scene.hpp"
#include "sim/simulation.hpp"
#include "study/cost_fit.hpp"

using namespace rbcx;

namespace {
// A spherical capsule at `level` on a lattice of R = `resolution` in a box of `box` R, with the
// given kernel: its seconds per step after a warm-up, over at least 0.4 s of steps.
study::Measurement measure(int level, double resolution, double box, const char* kernel) {
  const std::string toml = "[cell]\nshape = \"sphere\"\nC = 1\nmesh_level = " + std::to_string(level) +
                           "\n[flow]\nG = 0.01\n[domain]\nbox = " + std::to_string(box) +
                           "\nresolution = " + std::to_string(resolution) + "\nkernel = \"" + kernel + "\"\n";
  sim::Simulation s(scene::run_setup(scene::parse(toml, "cost")));
  s.run(10);  // first touch, caches, OpenMP team
  using clock = std::chrono::steady_clock;
  long steps = 0;
  const auto t0 = clock::now();
  double seconds = 0;
  while (seconds < 0.4 || steps < 20) {
    s.run(5);
    steps += 5;
    seconds = std::chrono::duration<double>(clock::now() - t0).count();
  }
  const double cells = std::pow(static_cast<double>(s.units().n), 3);
  const int points = sim::kernel_points(coupling::width(s.setup().kernel));
  const sim::StepTimes& w = s.times();
  std::printf("level %d, %d^3 cells, %s: %.3g ms/step (membrane %.2f spread %.2f interpolate %.2f lattice %.2f of %.2f s)\n", level, s.units().n, kernel, 1e3 * seconds / steps, w.membrane, w.spread, w.interpolate, w.lattice, w.total());
  return {cells, static_cast<double>(s.cell().mesh.size()), points, seconds / steps};
}
}  // namespace

TEST(CostModel, PredictsRunsItWasNotFittedOnWithin30Percent) {
  // Fitted on lattice-heavy and membrane-heavy runs with two kernels ...
  const std::vector<study::Measurement> fit_runs{
      measure(2, 3.3, 10, "4-point"),  // 33^3 cells, 162 nodes
      measure(3, 8.0, 10, "4-point"),  // 80^3, 642
      measure(4, 6.0, 6, "4-point"),   // 36^3, 2562
      measure(4, 6.0, 6, "2-point"),
  };
  const sim::CostModel model = study::fit_cost(fit_runs);
  std::printf("fit: %.3g s per cell, %.3g + %.3g x points s per node\n", model.per_cell, model.per_node,
              model.per_node_point);
  // ... it predicts runs in between, of other shapes of the same ladder.
  for (const study::Measurement& m : {measure(3, 5.57, 10, "4-point"), measure(3, 5.57, 10, "2-point"),
                                      measure(4, 11.1, 6, "3-point")}) {
    const double e = study::prediction_error(model, m);
    std::printf("  %.3g cells, %.0f nodes, %d points: predicted %+.0f%%\n", m.cells, m.nodes, m.kernel_points, 100 * e);
    EXPECT_LT(std::abs(e), 0.30) << m.cells << " cells, " << m.nodes << " nodes, " << m.kernel_points << " points";
  }
}
