#include "app/study_rows.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace rbcx::app {

namespace {
std::string format(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// y(t) by linear interpolation in a sampled series (NaN outside it).
double at(const std::vector<double>& t, const std::vector<double>& y, double x) {
  if (t.empty() || x < t.front() - 1e-9 || x > t.back() + 1e-9) return NAN;
  const auto it = std::lower_bound(t.begin(), t.end(), x);
  if (it == t.begin()) return y.front();
  if (it == t.end()) return y.back();
  const std::size_t k = static_cast<std::size_t>(it - t.begin());
  const double w = (x - t[k - 1]) / (t[k] - t[k - 1]);
  return (1 - w) * y[k - 1] + w * y[k];
}

}  // namespace

void compare(std::vector<Rung>& rungs, const Rung& fine, double T) {
  for (Rung& g : rungs) {
    if (!g.ok()) continue;
    g.D_at = at(g.t, g.D, T);
    g.theta_at = at(g.t, g.theta, T);
    g.err_D = std::abs(g.D_at - at(fine.t, fine.D, T));
    g.err_theta = std::abs(std::remainder(g.theta_at - at(fine.t, fine.theta, T), 180.0));
    g.max_err_D = 0;
    for (std::size_t k = 0; k < fine.t.size(); ++k)
      if (fine.t[k] <= T + 1e-9) g.max_err_D = std::max(g.max_err_D, std::abs(at(g.t, g.D, fine.t[k]) - fine.D[k]));
  }
}

std::string table_markdown(const std::vector<Rung>& rungs, const Rung* fine, double T,
                           const std::optional<study::Published>& pub) {
  std::ostringstream m;
  m << "| run | nodes | lattice | kernel | ms/step | s per t* | total s | peak MB | D_xy(" << T << ") | theta(" << T
    << ") | err D | err theta | max err D | model ms/step (left out) |" << (pub ? " D - published |" : "") << "\n";
  m << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|" << (pub ? "---|" : "") << "\n";
  for (const Rung& g : rungs) {
    m << "| " << g.label << (fine == &g ? " (finest)" : "") << " | " << g.nodes << " | " << g.n << "^3 | "
      << g.kernel << " | ";
    if (!g.ok()) {
      m << "failed (exit " << g.exit_code << "): " << g.failure << " |||||||||" << (pub ? "|" : "") << "\n";
      continue;
    }
    m << format("%.3g", 1e3 * g.seconds_per_step) << " | " << format("%.3g", g.seconds_per_tstar) << " | "
      << format("%.3g", g.total) << " | " << format("%.0f", g.peak_mb) << " | " << format("%.4f", g.D_at) << " | "
      << format("%.2f", g.theta_at) << " | " << (fine == &g ? "-" : format("%.2e", g.err_D)) << " | "
      << (fine == &g ? "-" : format("%.2f", g.err_theta)) << " | " << (fine == &g ? "-" : format("%.2e", g.max_err_D))
      << " | " << format("%.3g", 1e3 * g.model)
      << (std::isnan(g.loo) ? std::string() : " (" + format("%+.0f%%", 100 * g.loo) + ")") << " |";
    if (pub) m << " " << format("%+.4f", g.D_at - pub->D) << " |";
    m << "\n";
  }
  return m.str();
}

std::string table_csv(const std::vector<Rung>& rungs, const Rung* fine) {
  std::ostringstream c;
  c << "name,level,nodes,lattice_n,resolution,kernel,finest,exit_code,seconds_per_step,seconds_per_tstar,"
       "total_seconds,peak_mb,D_xy,theta_deg,error_D,error_theta_deg,max_error_D,model_seconds_per_step,"
       "leave_one_out_error\n";
  for (const Rung& g : rungs)
    c << g.name << "," << g.level << "," << g.nodes << "," << g.n << "," << format("%.6g", g.R) << "," << g.kernel << ","
      << (fine == &g) << "," << g.exit_code << "," << format("%.6g", g.seconds_per_step) << ","
      << format("%.6g", g.seconds_per_tstar) << "," << format("%.6g", g.total) << "," << format("%.6g", g.peak_mb) << ","
      << format("%.8g", g.D_at) << "," << format("%.6g", g.theta_at) << "," << format("%.6g", g.err_D) << ","
      << format("%.6g", g.err_theta) << "," << format("%.6g", g.max_err_D) << "," << format("%.6g", g.model) << ","
      << format("%.4g", g.loo) << "\n";
  return c.str();
}

}  // namespace rbcx::app
