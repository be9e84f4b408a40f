#pragma once
// The rows of `rbcx study cost`: one run of the ladder, what it is and what it measured; the
// errors against the finest run; the Markdown and CSV tables.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "study/published.hpp"

namespace rbcx::app {

// One rung of the ladder: what it is, then what it measured.
struct Rung {
  int level = 0;
  std::string resolution;  // "match" or a number
  std::string kernel;      // "2-point" ...
  bool single = false;     // single-precision populations
  std::string name, label;
  std::vector<std::string> sets;
  double R = 0;
  int n = 0, nodes = 0, points = 0;
  double steps_per_tstar = 0, predicted = 0;
  // measured
  int exit_code = -1;
  std::string failure;
  double seconds_per_step = 0, seconds_per_tstar = 0, total = 0, peak_mb = 0;
  std::vector<double> t, D, theta;
  double D_at = NAN, theta_at = NAN, err_D = NAN, err_theta = NAN, max_err_D = NAN, model = NAN, loo = NAN;
  bool ok() const { return exit_code == 0; }
};

// Errors against the finest run: D_xy and theta at T, and the largest D_xy difference over
// [0, T] (robust against curves that cross at T).
void compare(std::vector<Rung>& rungs, const Rung& fine, double T);

std::string table_markdown(const std::vector<Rung>& rungs, const Rung* fine, double T,
                           const std::optional<study::Published>& pub);
std::string table_csv(const std::vector<Rung>& rungs, const Rung* fine);

}  // namespace rbcx::app
