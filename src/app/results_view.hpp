#pragma once
// From a results file to what the view layer draws: snapshots and time series.
#include <string>
#include <vector>

#include "io/results_reader.hpp"
#include "view/snapshot.hpp"
#include "view/views.hpp"

namespace rbcx::app {

// Snapshot k with its diagnostics (D_xy and theta from the time-series row at the same t*).
view::Snapshot load_snapshot(const io::ResultsReader& r, std::size_t k);

// The run's D_xy(t*) and theta(t*) as plot series.
void load_series(const io::ResultsReader& r, const std::string& label, view::Rgba colour, std::vector<view::Series>& d_xy,
                 std::vector<view::Series>& theta);

// Published curves from a CSV file: a header line `t_star,<quantity>[,<quantity>...]` with
// quantities D_xy and/or theta_deg, then numbers. Throws std::runtime_error naming the file, line
// and what is allowed.
void load_reference_csv(const std::string& path, std::vector<view::Series>& d_xy, std::vector<view::Series>& theta);

// A figure from saved results: what `rbcx render` draws and a recording's [[figure]] asks for.
struct FigureSpec {
  std::string view = "3d";           // 3d | profile | montage | plot
  std::vector<double> times;         // snapshot t*; empty: the last (3d, profile) or 4 spread (montage);
                                     // plot: {from, to}, the t* window (empty: the whole run)
  view::ViewOptions options;
  bool montage_3d = false;
  std::vector<std::string> labels;   // one per run (plot legends, montage titles)
  std::vector<std::string> references;  // CSV curves for plots
};
// Several runs: plot overlays them; montage shows one panel per run at the first time. Throws
// std::runtime_error for a time outside a run or a run without snapshots.
view::Frame figure_frame(const std::vector<const io::ResultsReader*>& runs, const FigureSpec& f);

}  // namespace rbcx::app
