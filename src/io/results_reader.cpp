#include "io/results_reader.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rbcx::io {

namespace {
// Dimensions of a dataset (empty if it does not exist).
std::vector<hsize_t> dims_of(hid_t file, const char* name) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) return {};
  hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
  if (d < 0) return {};
  hid_t sp = H5Dget_space(d);
  const int rank = H5Sget_simple_extent_ndims(sp);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(sp, dims.data(), nullptr);
  H5Sclose(sp);
  H5Dclose(d);
  return dims;
}
// Reads attribute `name` of `obj` as `count` values of `type` into `out`: false if it is absent,
// not convertible, or holds another number of values (an array where one number belongs would
// overrun `out`; found by scripts/fuzz's results target).
bool read_attribute(hid_t obj, const char* name, hid_t type, void* out, hssize_t count) {
  if (H5Aexists(obj, name) <= 0) return false;
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0) return false;
  hid_t sp = H5Aget_space(a);
  const bool fits = sp >= 0 && H5Sget_simple_extent_npoints(sp) == count;
  if (sp >= 0) H5Sclose(sp);
  const bool ok = fits && H5Aread(a, type, out) >= 0;
  H5Aclose(a);
  return ok;
}
}  // namespace

void ResultsReader::fail(const std::string& what) const { throw std::runtime_error(path_ + ": " + what); }

ResultsReader::ResultsReader(const std::string& path) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (H5Fis_hdf5(path.c_str()) <= 0) fail("missing, or not an HDF5 file");
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) fail("cannot open as HDF5");
  try {
    if (H5Aexists(file_, "rbcx_version") <= 0 || !H5Lexists(file_, "/snapshots", H5P_DEFAULT) ||
        H5Lexists(file_, "/mesh", H5P_DEFAULT) <= 0)
      fail("not an rbcx results file (no rbcx_version attribute, /mesh or /snapshots)");
    const std::vector<hsize_t> tri = dims_of(file_, "/mesh/triangles");
    const std::vector<hsize_t> ref = dims_of(file_, "/mesh/reference");
    if (tri.size() != 2 || tri[1] != 3 || ref.size() != 2 || ref[1] != 3) fail("/mesh is incomplete");
    nodes_ = static_cast<int>(ref[0]);
    triangles_.resize(tri[0]);
    hid_t d = H5Dopen2(file_, "/mesh/triangles", H5P_DEFAULT);
    const herr_t e = H5Dread(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, triangles_.data());
    H5Dclose(d);
    if (e < 0) fail("cannot read /mesh/triangles");
    for (const auto& t : triangles_)
      for (int v : t)
        if (v < 0 || v >= nodes_) fail("/mesh/triangles refers to a node that does not exist");
    const std::vector<hsize_t> ts = dims_of(file_, "/snapshots/t_star");
    const std::vector<hsize_t> xs = dims_of(file_, "/snapshots/positions");
    if (ts.size() != 1 || xs.size() != 3 || xs[1] != ref[0] || xs[2] != 3) fail("/snapshots is incomplete");
    // A killed run may have written one more time than positions: use the rows both have.
    times_.resize(ts[0]);
    d = H5Dopen2(file_, "/snapshots/t_star", H5P_DEFAULT);
    if (ts[0]) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, times_.data());
    H5Dclose(d);
    times_.resize(std::min<std::size_t>(ts[0], xs[0]));
    const std::vector<hsize_t> us = dims_of(file_, "/snapshots/velocity_slice");
    if (us.size() == 4 && us[3] == 2 && us[0] >= times_.size()) {
      slice_ny_ = static_cast<int>(us[1]);
      slice_nx_ = static_cast<int>(us[2]);
      hid_t ds = H5Dopen2(file_, "/snapshots/velocity_slice", H5P_DEFAULT);
      for (auto [name, out] : {std::pair{"x0_R", &slice_x0_}, std::pair{"spacing_R", &slice_dx_}})
        if (!read_attribute(ds, name, H5T_NATIVE_DOUBLE, out, 1)) slice_nx_ = 0;
      H5Dclose(ds);
    }
  } catch (...) {
    H5Fclose(file_);
    throw;
  }
}

ResultsReader::~ResultsReader() {
  if (file_ >= 0) H5Fclose(file_);
}

double ResultsReader::attribute(const std::string& name) const {
  if (H5Aexists(file_, name.c_str()) <= 0) fail("no root attribute '" + name + "'");
  double v = 0;
  if (!read_attribute(file_, name.c_str(), H5T_NATIVE_DOUBLE, &v, 1)) fail("root attribute '" + name + "' is not a number");
  return v;
}

std::string ResultsReader::text_attribute(const std::string& name) const {
  if (H5Aexists(file_, name.c_str()) <= 0) return "";
  hid_t a = H5Aopen(file_, name.c_str(), H5P_DEFAULT);
  hid_t t = H5Aget_type(a);
  std::string s;
  hid_t sp = H5Aget_space(a);
  const bool one = sp >= 0 && H5Sget_simple_extent_npoints(sp) == 1;
  if (sp >= 0) H5Sclose(sp);
  if (one && H5Tget_class(t) == H5T_STRING && !H5Tis_variable_str(t)) {
    s.resize(H5Tget_size(t));
    H5Aread(a, t, s.data());
    s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
  }
  H5Tclose(t);
  H5Aclose(a);
  return s;
}

bool ResultsReader::has_attribute(const std::string& name) const { return H5Aexists(file_, name.c_str()) > 0; }

int ResultsReader::lattice_edge() const {
  if (!has_attribute("lattice_shape")) fail("no root attribute 'lattice_shape'");
  int shape[3] = {0, 0, 0};
  if (!read_attribute(file_, "lattice_shape", H5T_NATIVE_INT, shape, 3))
    fail("root attribute 'lattice_shape' is not three integers");
  return shape[0];
}

const std::vector<double>& ResultsReader::reference() const {
  if (!reference_.empty()) return reference_;
  std::vector<double> v(3 * static_cast<std::size_t>(nodes_));
  hid_t d = H5Dopen2(file_, "/mesh/reference", H5P_DEFAULT);
  const herr_t e = H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  if (e < 0) fail("cannot read /mesh/reference");
  reference_ = std::move(v);
  return reference_;
}

bool ResultsReader::has(const std::string& dataset) const { return !dims_of(file_, dataset.c_str()).empty(); }

const std::vector<double>& ResultsReader::series(const std::string& name) const {
  if (const auto it = series_.find(name); it != series_.end()) return it->second;
  const std::string full = "/timeseries/" + name;
  if (dims_of(file_, full.c_str()).size() != 1) fail("no time series " + full);
  return series_[name] = column(full);
}

std::vector<double> ResultsReader::column(const std::string& full) const {
  const std::vector<hsize_t> n = dims_of(file_, full.c_str());
  if (n.size() != 1) fail("no 1-D dataset " + full);
  std::vector<double> v(n[0]);
  hid_t d = H5Dopen2(file_, full.c_str(), H5P_DEFAULT);
  const herr_t e = n[0] ? H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) : 0;
  H5Dclose(d);
  if (e < 0) fail("cannot read " + full);
  return v;
}

// Row k of a dataset whose first dimension counts snapshots; `row` values per snapshot.
std::vector<double> ResultsReader::read_rows(const char* name, std::size_t k, std::size_t row) const {
  if (k >= times_.size()) fail("snapshot " + std::to_string(k) + " does not exist");
  hid_t d = H5Dopen2(file_, name, H5P_DEFAULT);
  hid_t fs = H5Dget_space(d);
  const int rank = H5Sget_simple_extent_ndims(fs);
  hsize_t start[4] = {k, 0, 0, 0}, count[4] = {1, 1, 1, 1};
  H5Sget_simple_extent_dims(fs, count, nullptr);
  count[0] = 1;
  H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, nullptr, count, nullptr);
  const hsize_t flat = row;
  hid_t ms = H5Screate_simple(1, &flat, nullptr);
  std::vector<double> v(row);
  const herr_t e = rank >= 2 ? H5Dread(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, v.data()) : -1;
  H5Sclose(ms);
  H5Sclose(fs);
  H5Dclose(d);
  if (e < 0) fail(std::string("cannot read ") + name + " of snapshot " + std::to_string(k));
  return v;
}

std::vector<double> ResultsReader::positions(std::size_t k) const {
  return read_rows("/snapshots/positions", k, 3 * static_cast<std::size_t>(nodes_));
}

std::vector<double> ResultsReader::slice(std::size_t k) const {
  if (!has_slices()) fail("no velocity slices (the run had the effect \"flow_field\" off)");
  return read_rows("/snapshots/velocity_slice", k, 2 * static_cast<std::size_t>(slice_nx_) * slice_ny_);
}

std::size_t ResultsReader::snapshot_at(double t) const {
  if (times_.empty()) fail("no snapshots (run.snapshot_every = 0, or the run stopped before the first)");
  const double half = times_.size() > 1 ? 0.5 * (times_.back() - times_.front()) / (times_.size() - 1) : 0.0;
  if (!(t >= times_.front() - half - 1e-9 && t <= times_.back() + half + 1e-9)) {
    char b[160];
    std::snprintf(b, sizeof b, "t* = %g is outside the snapshots, which run from t* = %g to %g", t, times_.front(),
                  times_.back());
    fail(b);
  }
  std::size_t best = 0;
  for (std::size_t k = 1; k < times_.size(); ++k)
    if (std::abs(times_[k] - t) < std::abs(times_[best] - t)) best = k;
  return best;
}

}  // namespace rbcx::io
