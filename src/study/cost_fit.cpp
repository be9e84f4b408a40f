#include "study/cost_fit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rbcx::study {

namespace {
// The model's three columns for one run, divided by its time (relative least squares).
Eigen::Vector3d row(const Measurement& m) {
  return Eigen::Vector3d(m.cells, m.nodes, m.nodes * m.kernel_points) / m.seconds_per_step;
}
}  // namespace

sim::CostModel fit_cost(const std::vector<Measurement>& m) {
  if (m.size() < 2) throw std::invalid_argument("the cost model needs at least two measured runs");
  for (const Measurement& x : m)
    if (!(x.seconds_per_step > 0) || !(x.cells > 0) || !(x.nodes >= 0))
      throw std::invalid_argument("a measured run has no time or no cells");
  const int n = static_cast<int>(m.size());
  Eigen::MatrixXd A(n, 3);
  for (int i = 0; i < n; ++i) A.row(i) = row(m[i]).transpose();
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);

  // With one kernel the node columns are proportional: keep the kernel-point one.
  bool one_kernel = true;
  for (const Measurement& x : m) one_kernel = one_kernel && x.kernel_points == m[0].kernel_points;
  bool use[3] = {true, !one_kernel, true};
  // Drop terms that come out negative, one at a time, until all are >= 0.
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<int> cols;
    for (int c = 0; c < 3; ++c)
      if (use[c]) cols.push_back(c);
    Eigen::MatrixXd B(n, static_cast<int>(cols.size()));
    for (std::size_t j = 0; j < cols.size(); ++j) B.col(static_cast<int>(j)) = A.col(cols[j]);
    const Eigen::VectorXd x = B.colPivHouseholderQr().solve(ones);
    int worst = -1;
    for (std::size_t j = 0; j < cols.size(); ++j)
      if (x(static_cast<int>(j)) < 0 && (worst < 0 || x(static_cast<int>(j)) < x(worst))) worst = static_cast<int>(j);
    if (worst < 0 || cols.size() == 1) {
      double c[3] = {0, 0, 0};
      for (std::size_t j = 0; j < cols.size(); ++j) c[cols[j]] = std::max(0.0, x(static_cast<int>(j)));
      return sim::CostModel{c[0], c[1], c[2]};
    }
    use[cols[worst]] = false;
  }
  throw std::logic_error("fit_cost: no non-negative fit");  // unreachable: one column always fits
}

double prediction_error(const sim::CostModel& model, const Measurement& m) {
  return model.seconds_per_step(m.cells, m.nodes, m.kernel_points) / m.seconds_per_step - 1.0;
}

std::vector<double> leave_one_out(const std::vector<Measurement>& m) {
  std::vector<double> e(m.size(), std::numeric_limits<double>::quiet_NaN());
  if (m.size() < 3) return e;
  for (std::size_t i = 0; i < m.size(); ++i) {
    std::vector<Measurement> rest;
    for (std::size_t j = 0; j < m.size(); ++j)
      if (j != i) rest.push_back(m[j]);
    e[i] = prediction_error(fit_cost(rest), m[i]);
  }
  return e;
}

}  // namespace rbcx::study
