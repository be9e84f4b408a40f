#include "study/pareto.hpp"

#include <algorithm>
#include <numeric>

namespace rbcx::study {

std::vector<int> pareto_front(const std::vector<CostPoint>& p) {
  std::vector<int> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  // Cheapest first, and among equal costs the most accurate first; then a run is on the front
  // exactly when it beats the error of every cheaper one.
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return p[a].cost != p[b].cost ? p[a].cost < p[b].cost : p[a].error < p[b].error;
  });
  std::vector<int> front;
  for (int i : order)
    if (front.empty() || p[i].error < p[front.back()].error) front.push_back(i);
  return front;
}

}  // namespace rbcx::study
