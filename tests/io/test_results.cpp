// The results file: the documented names, equal-length series, and no half file replacing a
// whole one.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>

#include "io/results.hpp"
#include "io/results_reader.hpp"
#include "membrane/shapes.hpp"

using namespace rbcx;
namespace fs = std::filesystem;

namespace {
long length(hid_t f, const char* name) {
  hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  if (d < 0) return -1;
  hid_t sp = H5Dget_space(d);
  hsize_t dims[3] = {0, 0, 0};
  H5Sget_simple_extent_dims(sp, dims, nullptr);
  H5Sclose(sp);
  H5Dclose(d);
  return static_cast<long>(dims[0]);
}
double attr(hid_t f, const char* name) {
  double v = -1;
  hid_t a = H5Aopen(f, name, H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  return v;
}

// A fresh directory under the temporary one, its results path, and a level-2 cell to write.
struct Scratch {
  fs::path dir;
  std::string path;
  membrane::Cell cell;
  explicit Scratch(const char* name) : dir(fs::temp_directory_path() / name), path((dir / "results.h5").string()) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    membrane::CellSpec s;
    s.level = 2;
    cell = membrane::make_cell(s);
  }
};
}  // namespace

TEST(Results, WritesTheDocumentedLayout) {
  const Scratch sc("rbcx_results_test");
  const fs::path& dir = sc.dir;
  const std::string& path = sc.path;
  const membrane::Cell& c = sc.cell;
  {
    io::RunInfo info;
    info.G = 0.2;
    info.mesh_nodes = c.mesh.size();
    info.scene_toml = "[flow]\nG = 0.2\n";
    io::ResultsWriter w(path, info, c.mesh);
    for (int k = 0; k < 5; ++k) w.append({0.1 * k, 0.01 * k, 45.0 - k, 3.0 * k, 1.0, 1.0});
    w.snapshot(0.0, c.mesh.nodes);
    w.snapshot(0.4, c.mesh.nodes * 1.01);
    w.progress(1234, 5.5);
    EXPECT_TRUE(fs::exists(path + ".partial"));
    EXPECT_FALSE(fs::exists(path));  // not under its final name until complete
    w.finish();
  }
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char* n : {"/timeseries/t_star", "/timeseries/D_xy", "/timeseries/theta_deg",
                        "/timeseries/marker_angle_deg", "/timeseries/volume_rel", "/timeseries/area_rel",
                        "/timeseries/energy_elastic", "/timeseries/energy_bending", "/timeseries/min_angle_deg",
                        "/timeseries/lattice_mass", "/timeseries/wall_seconds"})
    EXPECT_EQ(length(f, n), 5) << n;
  EXPECT_EQ(length(f, "/snapshots/t_star"), 2);
  EXPECT_EQ(length(f, "/snapshots/positions"), 2);
  EXPECT_EQ(length(f, "/mesh/triangles"), 320);
  EXPECT_EQ(length(f, "/mesh/reference"), 162);
  EXPECT_DOUBLE_EQ(attr(f, "G"), 0.2);
  EXPECT_DOUBLE_EQ(attr(f, "wall_seconds"), 5.5);
  for (const char* a : {"Re", "C", "theta0_deg", "mesh_level", "mesh_nodes", "R_lattice", "tau", "lattice_shape",
                        "steps", "threads", "scene_toml", "rbcx_version"})
    EXPECT_GT(H5Aexists(f, a), 0) << a;
  // Snapshot positions are stored node by node (Nn x 3 per snapshot), as the reference is.
  double p[3];
  hid_t d = H5Dopen2(f, "/snapshots/positions", H5P_DEFAULT);
  hid_t fsp = H5Dget_space(d);
  const hsize_t start[3] = {1, 7, 0}, count[3] = {1, 1, 3};
  H5Sselect_hyperslab(fsp, H5S_SELECT_SET, start, nullptr, count, nullptr);
  hid_t msp = H5Screate_simple(3, count, nullptr);
  H5Dread(d, H5T_NATIVE_DOUBLE, msp, fsp, H5P_DEFAULT, p);
  for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(p[a], 1.01 * c.mesh.nodes(a, 7));
  H5Sclose(msp);
  H5Sclose(fsp);
  H5Dclose(d);
  H5Fclose(f);
  EXPECT_EQ(io::read_snapshot_times(path), (std::vector<double>{0.0, 0.4}));
  fs::remove_all(dir);
}

// The regime's cycles as a table: equal-length 1-D columns in their group, written again (a
// resumed run that had finished) replaced rather than refused, and read back by name.
TEST(Results, ColumnsAreWrittenWholeAndReplacedWhenWrittenAgain) {
  const Scratch sc("rbcx_results_columns_test");
  const fs::path& dir = sc.dir;
  const std::string& path = sc.path;
  const membrane::Cell& c = sc.cell;
  {
    io::ResultsWriter w(path, io::RunInfo{}, c.mesh);
    for (int k = 0; k < 3; ++k) w.append({0.1 * k, 0.01 * k, 45.0 - k, 3.0 * k, 1.0, 1.0});
    w.snapshot(0.0, c.mesh.nodes);
    w.columns("regime_cycles", {{"period", {1, 2, 3}}, {"D_mean", {0.4, 0.5, 0.6}}});
    w.columns("regime_cycles", {{"period", {16.1, 15.9}}, {"D_mean", {0.6, 0.61}}, {"t_start", {}}});
    w.finish();
  }
  const io::ResultsReader r(path);
  EXPECT_EQ(r.column("/regime_cycles/period"), (std::vector<double>{16.1, 15.9}));
  EXPECT_EQ(r.column("/regime_cycles/D_mean"), (std::vector<double>{0.6, 0.61}));
  EXPECT_TRUE(r.column("/regime_cycles/t_start").empty());
  EXPECT_THROW(r.column("/regime_cycles/nothing"), std::runtime_error);
  fs::remove_all(dir);
}

TEST(Results, ReadingAForeignFileIsAClearError) {
  const fs::path p = fs::temp_directory_path() / "rbcx_not_hdf5.h5";
  std::ofstream(p) << "hello";
  try {
    io::read_snapshot_times(p.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not an HDF5 file"), std::string::npos);
  }
  fs::remove(p);
}

// The reader gives back what the writer stored: mesh, snapshots and velocity slices.
TEST(ResultsReader, RoundTripsSnapshotsAndSlices) {
  const fs::path dir = fs::temp_directory_path() / "rbcx_reader_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "results.h5").string();
  membrane::CellSpec s;
  s.level = 1;
  const membrane::Cell c = membrane::make_cell(s);
  const int nx = 5, ny = 4;
  std::vector<double> slice(2 * nx * ny);
  for (std::size_t i = 0; i < slice.size(); ++i) slice[i] = 0.5 * static_cast<double>(i);
  {
    io::RunInfo info;
    info.G = 0.05;
    info.rbcx_version = "test";
    info.slice_nx = nx;
    info.slice_ny = ny;
    info.slice_x0_R = -2.0;
    info.slice_spacing_R = 0.25;
    io::ResultsWriter w(path, info, c.mesh);
    w.append({0.0, 0.0, 45.0, 0.0, 1.0, 1.0});
    w.snapshot(0.0, c.mesh.nodes, slice.data());
    w.snapshot(0.5, c.mesh.nodes * 2.0, slice.data());
    EXPECT_THROW(w.snapshot(1.0, c.mesh.nodes), std::logic_error);  // a slice is due with every snapshot
    w.finish();
  }
  const io::ResultsReader r(path);
  EXPECT_DOUBLE_EQ(r.attribute("G"), 0.05);
  EXPECT_EQ(r.nodes(), 42);
  EXPECT_EQ(r.triangles().size(), 80u);
  EXPECT_EQ(r.snapshot_times(), (std::vector<double>{0.0, 0.5}));
  const std::vector<double> x = r.positions(1);
  EXPECT_DOUBLE_EQ(x[3 * 7 + 2], 2.0 * c.mesh.nodes(2, 7));
  ASSERT_TRUE(r.has_slices());
  EXPECT_EQ(r.slice_nx(), nx);
  EXPECT_EQ(r.slice_ny(), ny);
  EXPECT_DOUBLE_EQ(r.slice_x0(), -2.0);
  EXPECT_DOUBLE_EQ(r.slice_spacing(), 0.25);
  EXPECT_EQ(r.slice(1), slice);
  EXPECT_EQ(r.series("theta_deg"), std::vector<double>{45.0});
  EXPECT_EQ(r.snapshot_at(0.3), 1u);
  EXPECT_THROW(r.snapshot_at(2.0), std::runtime_error);  // outside the run
  EXPECT_THROW(r.series("no_such_series"), std::runtime_error);
  EXPECT_THROW(r.positions(2), std::runtime_error);
  fs::remove_all(dir);
}

TEST(ResultsReader, RejectsFilesThatAreNotRbcxResults) {
  const fs::path dir = fs::temp_directory_path() / "rbcx_reader_foreign";
  fs::create_directories(dir);
  const std::string text = (dir / "text.h5").string(), empty = (dir / "empty.h5").string();
  std::ofstream(text) << "not hdf5";
  hid_t f = H5Fcreate(empty.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(f);
  for (const std::string& p : {text, empty, (dir / "missing.h5").string()}) {
    try {
      io::ResultsReader r(p);
      ADD_FAILURE() << p;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
  }
  fs::remove_all(dir);
}

// Attributes of another size than the layout's (an array where one number or three integers
// belong) are a clear error, not a read past the end of the value (found by scripts/fuzz).
TEST(ResultsReader, AttributesOfTheWrongSizeAreErrorsNotOverruns) {
  const fs::path dir = fs::temp_directory_path() / "rbcx_reader_attr_size";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "results.h5").string();
  membrane::CellSpec s;
  s.level = 1;
  const membrane::Cell c = membrane::make_cell(s);
  {
    io::RunInfo info;
    info.rbcx_version = "test";
    io::ResultsWriter w(path, info, c.mesh);
    w.snapshot(0.0, c.mesh.nodes);
    w.finish();
  }
  {
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    for (const char* name : {"lattice_shape", "G", "regime"}) H5Adelete(f, name);
    const hsize_t five = 5;
    hid_t sp = H5Screate_simple(1, &five, nullptr);
    const int ints[5] = {1, 2, 3, 4, 5};
    const double doubles[5] = {1, 2, 3, 4, 5};
    hid_t a = H5Acreate2(f, "lattice_shape", H5T_NATIVE_INT, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_INT, ints);
    H5Aclose(a);
    a = H5Acreate2(f, "G", H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, doubles);
    H5Aclose(a);
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, 4);
    a = H5Acreate2(f, "regime", t, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, "abc\0def\0ghi\0jkl\0mno");
    H5Aclose(a);
    H5Tclose(t);
    H5Sclose(sp);
    H5Fclose(f);
  }
  const io::ResultsReader r(path);
  EXPECT_THROW(r.lattice_edge(), std::runtime_error);
  EXPECT_THROW(r.attribute("G"), std::runtime_error);
  EXPECT_EQ(r.text_attribute("regime"), "");
  fs::remove_all(dir);
}
