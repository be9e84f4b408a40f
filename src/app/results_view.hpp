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

}  // namespace rbcx::app
