#pragma once
// Fitting the cost model (sim/cost.hpp) to measured runs, and judging it on runs it has not seen.
#include <string>
#include <vector>

#include "sim/cost.hpp"

namespace rbcx::study {

struct Measurement {
  double cells = 0, nodes = 0;
  int kernel_points = 64;
  double seconds_per_step = 0;
};

// Least squares on the relative error (each run weighs the same, whatever its size), with every
// coefficient >= 0: a term whose best value would be negative is left out and the rest refitted.
// A term the measurements cannot tell apart from the others (all runs with one kernel, so
// per_node and per_node_point are the same column) is folded into per_node_point. Throws
// std::invalid_argument for fewer than two measurements.
sim::CostModel fit_cost(const std::vector<Measurement>& m);

// Prediction / measurement - 1.
double prediction_error(const sim::CostModel& model, const Measurement& m);

// Leave-one-out: for each run, the error of the model fitted on all the others (NaN where the
// others cannot be fitted).
std::vector<double> leave_one_out(const std::vector<Measurement>& m);

}  // namespace rbcx::study
