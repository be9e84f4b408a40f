#pragma once
// A log-log scatter chart (error against cost) with its Pareto front joined and marked: the
// chart of `rbcx study cost`. No GL; the renderer draws the frame like any other.
#include <string>
#include <vector>

#include "view/frame.hpp"
#include "view/views.hpp"

namespace rbcx::view {

struct ChartPoint {
  std::string label;
  double x = 0, y = 0;    // both > 0 (log axes); others are left out
  bool on_front = false;  // filled and joined; the rest hollow
};

struct ChartOptions {
  int width = 1280, height = 720;
  std::string title, xlabel, ylabel;
  // A vertical dashed line (e.g. the cost of the reference run, whose error is 0 by definition).
  double x_line = 0;  // <= 0: none
  std::string x_line_label;
};

// `axes` (if given) receives the axes in log10 units: to_pixel(log10 x, log10 y).
Frame view_loglog_chart(const std::vector<ChartPoint>& p, const ChartOptions& o, Axes* axes = nullptr);

// Decade ticks for [10^a, 10^b] (a, b in log10), with 2 and 5 between when the span is short.
std::vector<double> log_ticks(double a, double b);

}  // namespace rbcx::view
