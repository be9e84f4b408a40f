// The cost model (sim/cost.hpp), fitted the way `rbcx study cost` fits it, predicts the time per
// step of runs it was not fitted on within 30% (issue: "its predictions are tested against
// measured runs"). Fit and check are measured in the same process on the same machine, so the
// test holds wherever it runs; it runs alone (RUN_SERIAL), since another process on the same
// cores would change the times it compares.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <string>

#include "scene/scene.hpp"
#include "sim/simulation.hpp"
#include "study/cost_fit.hpp"

using namespace rbcx;

namespace {
// A spherical capsule at `level` on its matched lattice (mean mesh edge = dx, as the study's
// ladder has it) in a box of `box` R, with the given kernel: seconds per step after a warm-up,
// the best of three stretches of at least 0.25 s (the machine's own drift is +-10%).
study::Measurement measure(int level, double box, const char* kernel) {
  const std::string toml = "[cell]\nshape = \"sphere\"\nC = 1\nmesh_level = " + std::to_string(level) +
                           "\n[flow]\nG = 0.01\n[domain]\nbox = " + std::to_string(box) + "\nkernel = \"" + kernel + "\"\n";
  sim::Simulation s(scene::run_setup(scene::parse(toml, "cost")));
  s.run(10);  // first touch, caches, OpenMP team
  using clock = std::chrono::steady_clock;
  double best = 1e30;
  for (int rep = 0; rep < 3; ++rep) {
    long n = 0;
    const auto t0 = clock::now();
    double sec = 0;
    while (sec < 0.25 || n < 10) {
      s.run(5);
      n += 5;
      sec = std::chrono::duration<double>(clock::now() - t0).count();
    }
    best = std::min(best, sec / n);
  }
  const double cells = std::pow(static_cast<double>(s.units().n), 3);
  const int points = sim::kernel_points(coupling::width(s.setup().kernel));
  std::printf("level %d, %d^3 cells, %s: %.3g ms/step\n", level, s.units().n, kernel, 1e3 * best);
  return {cells, static_cast<double>(s.cell().mesh.size()), points, best};
}
}  // namespace

TEST(CostModel, PredictsRunsItWasNotFittedOnWithin30Percent) {
  // Fitted on a ladder of matched meshes in two box sizes (lattice-heavy and membrane-heavy
  // runs) with two kernels ...
  const std::vector<study::Measurement> fit_runs{
      measure(2, 10, "4-point"),  // 33^3 cells, 162 nodes
      measure(3, 10, "4-point"),  // 66^3, 642
      measure(3, 10, "2-point"),
      measure(3, 5, "4-point"),   // 33^3, 642
      measure(4, 5, "4-point"),   // 66^3, 2562
      measure(4, 5, "2-point"),
  };
  const sim::CostModel model = study::fit_cost(fit_runs);
  std::printf("fit: %.3g s per cell, %.3g + %.3g x points s per node\n", model.per_cell, model.per_node,
              model.per_node_point);
  // ... it predicts runs in between: other boxes, the third kernel.
  for (const study::Measurement& m : {measure(3, 7.5, "3-point"), measure(3, 7.5, "2-point"), measure(4, 4, "3-point"),
                                      measure(2, 14, "4-point")}) {
    const double e = study::prediction_error(model, m);
    std::printf("  %.3g cells, %.0f nodes, %d points: predicted %+.0f%%\n", m.cells, m.nodes, m.kernel_points, 100 * e);
    EXPECT_LT(std::abs(e), 0.30) << m.cells << " cells, " << m.nodes << " nodes, " << m.kernel_points << " points";
  }
}
