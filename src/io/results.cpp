#include "io/results.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace rbcx::io {

namespace {
const char* series_names[sample_fields] = {"t_star",         "D_xy",           "theta_deg",     "marker_angle_deg",
                                           "volume_rel",     "area_rel",       "energy_elastic", "energy_bending",
                                           "energy_area",    "energy_volume",  "min_angle_deg",  "lattice_mass",
                                           "wall_seconds",   "axis_deg"};

void check(herr_t e, const char* what) {
  if (e < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
}
hid_t check_id(hid_t id, const char* what) {
  if (id < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
  return id;
}

// A scalar attribute, created or overwritten.
template <class V>
void attr_scalar(hid_t obj, const char* name, hid_t type, V v) {
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Aexists(obj, name) > 0 ? H5Aopen(obj, name, H5P_DEFAULT) : H5Acreate2(obj, name, type, sp, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(a, type, &v), name);
  H5Aclose(a);
  H5Sclose(sp);
}
void attr_double(hid_t obj, const char* name, double v) { attr_scalar(obj, name, H5T_NATIVE_DOUBLE, v); }
void attr_long(hid_t obj, const char* name, long v) { attr_scalar(obj, name, H5T_NATIVE_LONG, v); }
void attr_ints(hid_t obj, const char* name, const int* v, hsize_t n) {
  hid_t sp = H5Screate_simple(1, &n, nullptr);
  hid_t a = H5Acreate2(obj, name, H5T_NATIVE_INT, sp, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(a, H5T_NATIVE_INT, v), name);
  H5Aclose(a);
  H5Sclose(sp);
}
void attr_string(hid_t obj, const char* name, const std::string& v) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, v.size() + 1);
  H5Tset_strpad(t, H5T_STR_NULLTERM);
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(a, t, v.c_str()), name);
  H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
}

// An extendible dataset of `rank` dims whose first dimension grows.
hid_t extendible(hid_t parent, const char* name, int rank, const hsize_t* chunk, const hsize_t* tail) {
  hsize_t dims[4] = {0, 0, 0, 0}, maxd[4] = {H5S_UNLIMITED, 0, 0, 0};
  for (int r = 1; r < rank; ++r) dims[r] = maxd[r] = tail[r - 1];
  hid_t sp = H5Screate_simple(rank, dims, maxd);
  hid_t pl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(pl, rank, chunk);
  H5Pset_obj_track_times(pl, 0);  // no creation times: the same run gives the same bytes
  hid_t d = check_id(H5Dcreate2(parent, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, pl, H5P_DEFAULT), name);
  H5Pclose(pl);
  H5Sclose(sp);
  return d;
}

// Appends `count` rows (each of `row` doubles) at row index `at`.
void append_rows(hid_t d, int rank, long at, const hsize_t* tail, const double* data) {
  hsize_t dims[4] = {static_cast<hsize_t>(at + 1), 0, 0, 0}, start[4] = {static_cast<hsize_t>(at), 0, 0, 0},
          count[4] = {1, 0, 0, 0};
  for (int r = 1; r < rank; ++r) dims[r] = count[r] = tail[r - 1];
  check(H5Dset_extent(d, dims), "extend");
  hid_t fs = H5Dget_space(d);
  H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, nullptr, count, nullptr);
  hid_t ms = H5Screate_simple(rank, count, nullptr);
  check(H5Dwrite(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, data), "append");
  H5Sclose(ms);
  H5Sclose(fs);
}
}  // namespace

ResultsWriter::ResultsWriter(const std::string& path, const RunInfo& info, const membrane::Mesh& ref)
    : path_(path), partial_(path + ".partial"), nodes_(ref.size()) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as exceptions with context
  file_ = H5Fcreate(partial_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot create results file " + partial_);
  attr_double(file_, "G", info.G);
  attr_double(file_, "Re", info.Re);
  attr_double(file_, "C", info.C);
  attr_double(file_, "theta0_deg", info.theta0_deg);
  attr_long(file_, "mesh_level", info.mesh_level);
  attr_long(file_, "mesh_nodes", info.mesh_nodes);
  attr_double(file_, "R_lattice", info.R_lattice);
  attr_double(file_, "tau", info.tau);
  attr_ints(file_, "lattice_shape", info.lattice_shape, 3);
  attr_long(file_, "steps", 0);
  attr_double(file_, "wall_seconds", 0.0);
  attr_long(file_, "threads", info.threads);
  attr_long(file_, "marker_node", info.marker_node);
  attr_string(file_, "scene_toml", info.scene_toml);
  attr_string(file_, "rbcx_version", info.rbcx_version);

  // Objects carry no creation times, so a deterministic run writes an identical file.
  hid_t gpl = H5Pcreate(H5P_GROUP_CREATE), dpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(gpl, 0);
  H5Pset_obj_track_times(dpl, 0);
  hid_t mesh = H5Gcreate2(file_, "mesh", H5P_DEFAULT, gpl, H5P_DEFAULT);
  {
    std::vector<int> tri;
    for (const auto& t : ref.triangles) tri.insert(tri.end(), t.begin(), t.end());
    hsize_t d[2] = {ref.triangles.size(), 3};
    hid_t sp = H5Screate_simple(2, d, nullptr);
    hid_t ds = H5Dcreate2(mesh, "triangles", H5T_NATIVE_INT, sp, H5P_DEFAULT, dpl, H5P_DEFAULT);
    check(H5Dwrite(ds, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, tri.data()), "mesh/triangles");
    H5Dclose(ds);
    H5Sclose(sp);
    d[0] = static_cast<hsize_t>(ref.size());
    sp = H5Screate_simple(2, d, nullptr);
    ds = H5Dcreate2(mesh, "reference", H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, dpl, H5P_DEFAULT);
    // Eigen's Matrix3Xd is column-major 3 x Nn: exactly Nn x 3 row-major.
    check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, ref.nodes.data()), "mesh/reference");
    H5Dclose(ds);
    H5Sclose(sp);
  }
  H5Gclose(mesh);

  hid_t ts = H5Gcreate2(file_, "timeseries", H5P_DEFAULT, gpl, H5P_DEFAULT);
  const hsize_t chunk1[1] = {256};
  for (int k = 0; k < sample_fields; ++k) series_[k] = extendible(ts, series_names[k], 1, chunk1, nullptr);
  H5Gclose(ts);
  hid_t sn = H5Gcreate2(file_, "snapshots", H5P_DEFAULT, gpl, H5P_DEFAULT);
  snap_t_ = extendible(sn, "t_star", 1, chunk1, nullptr);
  const hsize_t tail[2] = {static_cast<hsize_t>(nodes_), 3};
  const hsize_t chunk3[3] = {1, static_cast<hsize_t>(nodes_), 3};
  snap_x_ = extendible(sn, "positions", 3, chunk3, tail);
  if (info.slice_nx > 0) {
    slice_tail_[0] = static_cast<hsize_t>(info.slice_ny);
    slice_tail_[1] = static_cast<hsize_t>(info.slice_nx);
    slice_tail_[2] = 2;
    const hsize_t chunk4[4] = {1, slice_tail_[0], slice_tail_[1], 2};
    snap_u_ = extendible(sn, "velocity_slice", 4, chunk4, slice_tail_);
    attr_string(snap_u_, "units", "gammadot R");
    attr_string(snap_u_, "layout", "[snapshot][y][x][ux, uy] in the plane z = 0 through the box centre");
    attr_double(snap_u_, "x0_R", info.slice_x0_R);
    attr_double(snap_u_, "spacing_R", info.slice_spacing_R);
  }
  H5Gclose(sn);
  H5Pclose(gpl);
  H5Pclose(dpl);
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

ResultsWriter::ResultsWriter(const std::string& path, long samples, long snapshots)
    : path_(path), partial_(path + ".partial") {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  namespace fs = std::filesystem;
  if (!fs::exists(partial_)) {
    if (!fs::exists(path)) throw std::runtime_error("cannot resume: neither " + path + " nor " + partial_ + " exists");
    fs::copy_file(path, partial_);
  }
  file_ = H5Fopen(partial_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot reopen " + partial_ + " to continue it");
  // Opens a growing dataset and cuts it back to `rows`.
  auto reopen = [&](const std::string& name, long rows, hsize_t* tail, int tail_rank) {
    hid_t d = H5Dopen2(file_, name.c_str(), H5P_DEFAULT);
    if (d < 0) throw std::runtime_error(partial_ + ": no " + name + " to continue");
    hid_t sp = H5Dget_space(d);
    hsize_t dims[4] = {0, 0, 0, 0};
    const int rank = H5Sget_simple_extent_ndims(sp);
    H5Sget_simple_extent_dims(sp, dims, nullptr);
    H5Sclose(sp);
    if (rank != tail_rank + 1 || dims[0] < static_cast<hsize_t>(rows))
      throw std::runtime_error(partial_ + ": " + name + " has " + std::to_string(dims[0]) + " rows, the checkpoint expects " +
                               std::to_string(rows));
    dims[0] = static_cast<hsize_t>(rows);
    check(H5Dset_extent(d, dims), "cut back");
    for (int r = 0; r < tail_rank; ++r) tail[r] = dims[r + 1];
    return d;
  };
  for (int k = 0; k < sample_fields; ++k) series_[k] = reopen(std::string("/timeseries/") + series_names[k], samples, nullptr, 0);
  snap_t_ = reopen("/snapshots/t_star", snapshots, nullptr, 0);
  hsize_t tail[3] = {0, 0, 0};
  snap_x_ = reopen("/snapshots/positions", snapshots, tail, 2);
  nodes_ = static_cast<int>(tail[0]);
  if (H5Lexists(file_, "/snapshots/velocity_slice", H5P_DEFAULT) > 0)
    snap_u_ = reopen("/snapshots/velocity_slice", snapshots, slice_tail_, 3);
  n_samples_ = samples;
  n_snapshots_ = snapshots;
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

ResultsWriter::~ResultsWriter() {
  try {
    finish();
  } catch (...) {
  }
}

void ResultsWriter::append(const Sample& s) {
  const double v[sample_fields] = {s.t_star,         s.D_xy,           s.theta_deg,   s.marker_angle_deg,
                                   s.volume_rel,     s.area_rel,       s.energy_elastic, s.energy_bending,
                                   s.energy_area,    s.energy_volume,  s.min_angle_deg,  s.lattice_mass,
                                   s.wall_seconds,   s.axis_deg};
  for (int k = 0; k < sample_fields; ++k) append_rows(series_[k], 1, n_samples_, nullptr, &v[k]);
  ++n_samples_;
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

void ResultsWriter::snapshot(double t, const membrane::Points& x, const double* slice) {
  if ((snap_u_ >= 0) != (slice != nullptr))
    throw std::logic_error("ResultsWriter::snapshot: a velocity slice must come with every snapshot or with none");
  append_rows(snap_t_, 1, n_snapshots_, nullptr, &t);
  const hsize_t tail[2] = {static_cast<hsize_t>(nodes_), 3};
  append_rows(snap_x_, 3, n_snapshots_, tail, x.data());
  if (slice) append_rows(snap_u_, 4, n_snapshots_, slice_tail_, slice);
  ++n_snapshots_;
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

void ResultsWriter::progress(long steps, double wall) {
  attr_long(file_, "steps", steps);
  attr_double(file_, "wall_seconds", wall);
}

void ResultsWriter::attribute(const std::string& name, double v) { attr_double(file_, name.c_str(), v); }
void ResultsWriter::attribute(const std::string& name, const std::string& v) {
  if (H5Aexists(file_, name.c_str()) > 0) H5Adelete(file_, name.c_str());
  attr_string(file_, name.c_str(), v);
}

void ResultsWriter::columns(const std::string& group,
                            const std::vector<std::pair<std::string, std::vector<double>>>& cols) {
  hid_t g = H5Lexists(file_, group.c_str(), H5P_DEFAULT) > 0 ? H5Gopen2(file_, group.c_str(), H5P_DEFAULT) : -1;
  if (g < 0) {
    hid_t gpl = H5Pcreate(H5P_GROUP_CREATE);
    H5Pset_obj_track_times(gpl, 0);
    g = H5Gcreate2(file_, group.c_str(), H5P_DEFAULT, gpl, H5P_DEFAULT);
    H5Pclose(gpl);
  }
  check_id(g, group.c_str());
  hid_t dpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(dpl, 0);
  for (const auto& [name, v] : cols) {
    if (H5Lexists(g, name.c_str(), H5P_DEFAULT) > 0) H5Ldelete(g, name.c_str(), H5P_DEFAULT);
    const hsize_t n = v.size();
    hid_t sp = H5Screate_simple(1, &n, nullptr);
    hid_t d = check_id(H5Dcreate2(g, name.c_str(), H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, dpl, H5P_DEFAULT), name.c_str());
    if (n) check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), name.c_str());
    H5Dclose(d);
    H5Sclose(sp);
  }
  H5Pclose(dpl);
  H5Gclose(g);
}

void ResultsWriter::finish() {
  if (finished_ || file_ < 0) return;
  finished_ = true;
  for (hid_t d : series_) H5Dclose(d);
  H5Dclose(snap_t_);
  H5Dclose(snap_x_);
  if (snap_u_ >= 0) H5Dclose(snap_u_);
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
  H5Fclose(file_);
  file_ = -1;
  if (std::rename(partial_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("cannot rename " + partial_ + " to " + path_);
}

std::vector<double> read_snapshot_times(const std::string& h5) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error(h5 + ": not an HDF5 file, or missing");
  hid_t d = H5Dopen2(f, "/snapshots/t_star", H5P_DEFAULT);
  if (d < 0) {
    H5Fclose(f);
    throw std::runtime_error(h5 + ": no /snapshots/t_star (not an rbcx results file?)");
  }
  hid_t sp = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(sp, &n, nullptr);
  std::vector<double> t(n);
  if (n) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.data());
  H5Sclose(sp);
  H5Dclose(d);
  H5Fclose(f);
  return t;
}

void write_xdmf(const std::string& xdmf, const std::string& h5, int nodes, int triangles, const std::vector<double>& t) {
  // For ParaView's default XDMF reader (Xdmf3ReaderS in ParaView 5.11): each snapshot's
  // geometry is a slab of /snapshots/positions named in the path, "file:/dataset|start:stride:
  // count:dimensions" (the reader takes no nested HyperSlab DataItem: it reads it as no
  // points). Checked with pvpython: a time step per snapshot, Nn points, Nt triangles. Without
  // snapshots the reference shape stands alone, so the file still opens as the cell.
  const std::string tmp = xdmf + ".partial";
  {
    std::ofstream o(tmp);
    auto topology = [&] {
      o << "    <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << triangles << "\">\n"
        << "      <DataItem Dimensions=\"" << triangles << " 3\" NumberType=\"Int\" Format=\"HDF\">" << h5
        << ":/mesh/triangles</DataItem>\n    </Topology>\n";
    };
    o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n";
    if (t.empty()) {
      o << "<Grid Name=\"reference\" GridType=\"Uniform\">\n";
      topology();
      o << "    <Geometry GeometryType=\"XYZ\">\n      <DataItem Dimensions=\"" << nodes
        << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/mesh/reference</DataItem>\n"
        << "    </Geometry>\n</Grid>\n";
    } else {
      o << "<Grid Name=\"membrane\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
      for (std::size_t k = 0; k < t.size(); ++k) {
        o << "  <Grid Name=\"t" << k << "\" GridType=\"Uniform\">\n"
          << "    <Time Value=\"" << t[k] << "\"/>\n";
        topology();
        o << "    <Geometry GeometryType=\"XYZ\">\n      <DataItem Dimensions=\"" << nodes
          << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/snapshots/positions|" << k
          << " 0 0:1 1 1:1 " << nodes << " 3:" << t.size() << " " << nodes << " 3</DataItem>\n"
          << "    </Geometry>\n  </Grid>\n";
      }
      o << "</Grid>\n";
    }
    o << "</Domain>\n</Xdmf>\n";
    if (!o) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), xdmf.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp);
}

}  // namespace rbcx::io
