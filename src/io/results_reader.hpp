#pragma once
// Reading a finished (or interrupted: the .partial of a killed run) rbcx results file, for the
// renderer and for tools. The layout is the one documented in results.hpp. Every failure is a
// std::runtime_error naming the file and what is missing.
#include <hdf5.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace rbcx::io {

class ResultsReader {
 public:
  explicit ResultsReader(const std::string& path);
  ~ResultsReader();
  ResultsReader(const ResultsReader&) = delete;
  ResultsReader& operator=(const ResultsReader&) = delete;

  const std::string& path() const { return path_; }
  double attribute(const std::string& name) const;         // a numeric root attribute
  std::string text_attribute(const std::string& name) const;  // "" if absent
  bool has_attribute(const std::string& name) const;
  int lattice_edge() const;  // cells per box edge (lattice_shape[0])
  bool has(const std::string& dataset) const;

  // /timeseries/NAME, e.g. "t_star", "D_xy", "theta_deg".
  // Read once and kept: renderers ask for the same series for every frame.
  const std::vector<double>& series(const std::string& name) const;
  // Any 1-D dataset by its full name, e.g. "/regime_cycles/period" (not kept).
  std::vector<double> column(const std::string& dataset) const;
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  int nodes() const { return nodes_; }
  const std::vector<double>& reference() const;  // /mesh/reference, Nn x 3 (read once)

  // Snapshots: times, then positions (Nn x 3, in R about the box centre) of snapshot k.
  const std::vector<double>& snapshot_times() const { return times_; }
  std::vector<double> positions(std::size_t k) const;
  // The snapshot nearest to t*; throws if t* lies outside [first, last] by more than half a
  // snapshot interval (so a typo does not silently show another time).
  std::size_t snapshot_at(double t_star) const;

  // Velocity slice of snapshot k (ny x nx x 2, units of gammadot R), if the run stored them.
  bool has_slices() const { return slice_nx_ > 0; }
  int slice_nx() const { return slice_nx_; }
  int slice_ny() const { return slice_ny_; }
  double slice_x0() const { return slice_x0_; }
  double slice_spacing() const { return slice_dx_; }
  std::vector<double> slice(std::size_t k) const;

 private:
  [[noreturn]] void fail(const std::string& what) const;
  std::vector<double> read_rows(const char* dataset, std::size_t k, std::size_t row) const;
  std::string path_;
  hid_t file_ = -1;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<double> times_;
  int nodes_ = 0, slice_nx_ = 0, slice_ny_ = 0;
  double slice_x0_ = 0, slice_dx_ = 0;
  mutable std::map<std::string, std::vector<double>> series_;
  mutable std::vector<double> reference_;
};

}  // namespace rbcx::io
