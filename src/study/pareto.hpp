#pragma once
// The Pareto front of runs that trade cost for error: a run is on it when no other run is both
// cheaper (or as cheap) and more accurate (or as accurate), and better in one of the two.
#include <vector>

namespace rbcx::study {

struct CostPoint {
  double cost = 0, error = 0;
};

// Indices of the runs on the front, cheapest first.
std::vector<int> pareto_front(const std::vector<CostPoint>& p);

}  // namespace rbcx::study
