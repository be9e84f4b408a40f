// The pieces of `rbcx study cost` that are plain arithmetic: the cost model's fit, the Pareto
// front, the published values, the chart's log ticks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "study/cost_fit.hpp"
#include "study/pareto.hpp"
#include "study/published.hpp"
#include "view/chart.hpp"

using namespace rbcx;

namespace {
// Runs timed exactly by a known model.
std::vector<study::Measurement> exact_runs(const sim::CostModel& truth) {
  std::vector<study::Measurement> m;
  for (double cells : {3e4, 2e5, 1.4e6})
    for (double nodes : {162.0, 2562.0})
      for (int points : {8, 64}) m.push_back({cells, nodes, points, truth.seconds_per_step(cells, nodes, points)});
  return m;
}
}  // namespace

TEST(CostFit, RecoversTheCoefficientsOfExactlyModelledRuns) {
  const sim::CostModel truth{5e-9, 2e-7, 1.5e-8};
  const sim::CostModel fit = study::fit_cost(exact_runs(truth));
  EXPECT_NEAR(fit.per_cell, truth.per_cell, 1e-9 * truth.per_cell);
  EXPECT_NEAR(fit.per_node, truth.per_node, 1e-7 * truth.per_node);
  EXPECT_NEAR(fit.per_node_point, truth.per_node_point, 1e-7 * truth.per_node_point);
  for (double e : study::leave_one_out(exact_runs(truth))) EXPECT_NEAR(e, 0.0, 1e-9);
}

TEST(CostFit, OneKernelFoldsTheNodeTermsAndNegativeTermsAreLeftOut) {
  // One kernel: per_node and per_node_point cannot be told apart; the fit still predicts exactly.
  std::vector<study::Measurement> m;
  const sim::CostModel truth{5e-9, 2e-7, 1.5e-8};
  for (const auto& r : exact_runs(truth))
    if (r.kernel_points == 64) m.push_back(r);
  const sim::CostModel fit = study::fit_cost(m);
  EXPECT_EQ(fit.per_node, 0.0);
  for (const auto& r : m) EXPECT_NEAR(study::prediction_error(fit, r), 0.0, 1e-9);
  // Runs whose node cost falls with nodes would need a negative coefficient: it is dropped.
  const std::vector<study::Measurement> odd{{1e5, 100, 64, 1e-3}, {2e5, 1000, 64, 1.9e-3}, {4e5, 100, 64, 4.1e-3}};
  const sim::CostModel f = study::fit_cost(odd);
  EXPECT_GE(f.per_cell, 0.0);
  EXPECT_GE(f.per_node, 0.0);
  EXPECT_GE(f.per_node_point, 0.0);
  EXPECT_THROW(study::fit_cost({odd[0]}), std::invalid_argument);
}

TEST(Pareto, KeepsExactlyTheRunsNoOtherBeats) {
  //                 0 cheap/bad   1 dominated by 0  2 mid        3 dominated by 2  4 dear/good
  const std::vector<study::CostPoint> p{{1, 0.1}, {2, 0.2}, {3, 0.01}, {3, 0.02}, {10, 0.001}};
  EXPECT_THAT(study::pareto_front(p), ::testing::ElementsAre(0, 2, 4));
  EXPECT_TRUE(study::pareto_front({}).empty());
}

TEST(Published, SmallDeformationTheoryAndTheNeoHookeanTable) {
  const auto d = study::published_steady_D("sphere", "skalak", 1.0, 0.0, 0.01);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->D, 0.0625, 1e-12);  // D = 6.25 G at C = 1 (reference notes 1.1)
  const auto nh = study::published_steady_D("sphere", "neo-hookean", 1.0, 0.0, 0.1);
  ASSERT_TRUE(nh);
  EXPECT_NEAR(nh->D, 0.387, 1e-12);
  EXPECT_NEAR(nh->spread, 0.005, 1e-12);
  // With Helfrich bending 0.0375 (Kb = 0.1125) at C = 1 the theory falls by 1/(1 + 11 Kb).
  const auto bent = study::published_steady_D("sphere", "skalak", 1.0, 0.0375, 0.005);
  ASSERT_TRUE(bent);
  EXPECT_NEAR(bent->D, 6.25 * 0.005 / (1.0 + 11.0 * 0.1125), 1e-12);
  EXPECT_FALSE(study::published_steady_D("biconcave", "skalak", 10.0, 0.0, 0.2));
  EXPECT_FALSE(study::published_steady_D("sphere", "skalak", 1.0, 0.0, 0.2));  // beyond O(G) theory
}

TEST(Chart, LogTicksAtDecadesAndBetweenOnShortSpans) {
  EXPECT_THAT(view::log_ticks(-3.2, 0.1), ::testing::ElementsAre(-3, -2, -1, 0));
  const auto t = view::log_ticks(-0.1, 1.1);
  ASSERT_EQ(t.size(), 4u);  // 1, 2, 5, 10
  EXPECT_NEAR(std::pow(10.0, t[1]), 2.0, 1e-12);
  EXPECT_NEAR(std::pow(10.0, t[2]), 5.0, 1e-12);
}
