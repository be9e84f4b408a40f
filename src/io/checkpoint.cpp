#include "io/checkpoint.hpp"

#include <hdf5.h>

#include <cstdio>
#include <stdexcept>

namespace rbcx::io {

namespace {
void put(hid_t f, const char* name, hid_t type, const void* v) {
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(f, name, type, sp, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t e = H5Awrite(a, type, v);
  H5Aclose(a);
  H5Sclose(sp);
  if (e < 0) throw std::runtime_error(std::string("checkpoint: cannot write ") + name);
}
void put_text(hid_t f, const char* name, const std::string& v) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, v.size() + 1);
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(f, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t e = H5Awrite(a, t, v.c_str());
  H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
  if (e < 0) throw std::runtime_error(std::string("checkpoint: cannot write ") + name);
}
void put_array(hid_t f, const char* name, int rank, const hsize_t* dims, const double* v) {
  hid_t sp = H5Screate_simple(rank, dims, nullptr);
  hid_t d = H5Dcreate2(f, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t e = d < 0 ? -1 : H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
  if (d >= 0) H5Dclose(d);
  H5Sclose(sp);
  if (e < 0) throw std::runtime_error(std::string("checkpoint: cannot write ") + name);
}
}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string tmp = path + ".partial";
  hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot create checkpoint " + tmp);
  try {
    put_text(f, "scene_toml", c.scene_toml);
    put_text(f, "rbcx_version", c.rbcx_version);
    put(f, "steps", H5T_NATIVE_LONG, &c.steps);
    put(f, "samples", H5T_NATIVE_LONG, &c.samples);
    put(f, "snapshots", H5T_NATIVE_LONG, &c.snapshots);
    put(f, "t_star", H5T_NATIVE_DOUBLE, &c.t_star);
    put(f, "population_layout", H5T_NATIVE_INT, &c.population_layout);
    const hsize_t n[1] = {c.populations.size()};
    put_array(f, "populations", 1, n, c.populations.data());
    const hsize_t x[2] = {static_cast<hsize_t>(c.positions.cols()), 3};
    put_array(f, "positions", 2, x, c.positions.data());
  } catch (...) {
    H5Fclose(f);
    std::remove(tmp.c_str());
    throw;
  }
  if (H5Fclose(f) < 0 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write checkpoint " + path + " (disk full?)");
  }
}

Checkpoint read_checkpoint(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (H5Fis_hdf5(path.c_str()) <= 0) throw std::runtime_error(path + ": no checkpoint here (missing, or not an HDF5 file)");
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error(path + ": cannot open the checkpoint");
  Checkpoint c;
  auto fail = [&](const std::string& what) {
    H5Fclose(f);
    throw std::runtime_error(path + ": not a complete rbcx checkpoint (" + what + ")");
  };
  // One value per attribute: an array where one belongs would overrun what it is read into.
  auto single = [&](hid_t a) {
    hid_t sp = H5Aget_space(a);
    const bool one = sp >= 0 && H5Sget_simple_extent_npoints(sp) == 1;
    if (sp >= 0) H5Sclose(sp);
    return one;
  };
  auto get = [&](const char* name, hid_t type, void* v) {
    if (H5Aexists(f, name) <= 0) fail(std::string("no ") + name);
    hid_t a = H5Aopen(f, name, H5P_DEFAULT);
    const herr_t e = single(a) ? H5Aread(a, type, v) : -1;
    H5Aclose(a);
    if (e < 0) fail(std::string("bad ") + name);
  };
  auto text = [&](const char* name) {
    if (H5Aexists(f, name) <= 0) fail(std::string("no ") + name);
    hid_t a = H5Aopen(f, name, H5P_DEFAULT);
    hid_t t = H5Aget_type(a);
    const bool ok = single(a) && H5Tget_class(t) == H5T_STRING && !H5Tis_variable_str(t);
    std::string s(ok ? H5Tget_size(t) : 0, '\0');
    if (ok) H5Aread(a, t, s.data());
    H5Tclose(t);
    H5Aclose(a);
    if (!ok) fail(std::string("bad ") + name);
    return s.substr(0, s.find('\0'));
  };
  c.scene_toml = text("scene_toml");
  c.rbcx_version = text("rbcx_version");
  get("steps", H5T_NATIVE_LONG, &c.steps);
  get("samples", H5T_NATIVE_LONG, &c.samples);
  get("snapshots", H5T_NATIVE_LONG, &c.snapshots);
  get("t_star", H5T_NATIVE_DOUBLE, &c.t_star);
  if (H5Aexists(f, "population_layout") > 0) get("population_layout", H5T_NATIVE_INT, &c.population_layout);
  auto array = [&](const char* name, int rank, hsize_t* dims) {
    if (H5Lexists(f, name, H5P_DEFAULT) <= 0) fail(std::string("no /") + name);
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    hid_t sp = H5Dget_space(d);
    const bool ok = H5Sget_simple_extent_ndims(sp) == rank;
    if (ok) H5Sget_simple_extent_dims(sp, dims, nullptr);
    H5Sclose(sp);
    H5Dclose(d);
    if (!ok) fail(std::string("bad /") + name);
  };
  hsize_t n[1] = {0}, x[2] = {0, 0};
  array("populations", 1, n);
  array("positions", 2, x);
  if (x[1] != 3) fail("bad /positions");
  c.populations.resize(n[0]);
  c.positions.resize(3, static_cast<Eigen::Index>(x[0]));
  hid_t d = H5Dopen2(f, "populations", H5P_DEFAULT);
  herr_t e = H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.populations.data());
  H5Dclose(d);
  d = H5Dopen2(f, "positions", H5P_DEFAULT);
  e = e < 0 ? e : H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.positions.data());
  H5Dclose(d);
  H5Fclose(f);
  if (e < 0) throw std::runtime_error(path + ": cannot read the checkpoint's arrays");
  return c;
}

}  // namespace rbcx::io
